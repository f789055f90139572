// The `methods:` list every task family reads (name, label, params), and the one-time, thread-safe
// training of those methods that every family with trained methods needs.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/stop_token.h"
#include "experiments/runner/thread_budget.h"
#include "experiments/spec/config_node.h"
#include "methods/api/method_registry.h"

namespace perceptbench::experiments {

/// One entry of an experiment file's `methods:` list.
struct MethodSpec {
  std::string name;   // registered method name (methods/register_builtin.cpp)
  std::string label;  // the rows' "method" column; unique in the list; defaults to `name`
  nlohmann::json params = nlohmann::json::object();  // the method's params (its FromJson checks them)
};

/// Reads `methods:` = [{name, label?, params?, ...}]. A label must be a valid method name (snake_case,
/// methods/api/method_registry.h) and unique. `per_item(item, &spec)` runs for every element after
/// name/label/params are read: it creates the method once (so an unknown name or a bad param fails
/// at planning time, at that element: see CheckCreatable) and reads the family's own extra keys.
/// Errors name the file:line:col of the element.
Result<std::vector<MethodSpec>> ReadMethodSpecs(
    const ConfigNode& methods, const std::function<Status(const ConfigNode& item, MethodSpec* spec)>& per_item);

/// The labels of `specs`, in order (the rows' "method" column).
inline std::vector<std::string> MethodLabels(const std::vector<MethodSpec>& specs) {
  std::vector<std::string> labels;
  for (const MethodSpec& m : specs) labels.push_back(m.label);
  return labels;
}

/// Creates `spec` with `params` (default: spec.params) from `registry` and discards it; an error
/// (unknown name, bad param) is reported at `item`.
template <class Interface>
Status CheckCreatable(const MethodRegistry<Interface>& registry, const MethodSpec& spec, const ConfigNode& item,
                      const nlohmann::json* params = nullptr) {
  auto made = registry.Create(spec.name, params ? *params : spec.params);
  if (!made.ok()) return item.Error(made.status().message());
  return Status::Ok();
}

/// Creates every method of `specs` from `registry` and trains it on `training` (Interface::Train),
/// up to `threads` methods at a time (ThreadBudget::ForEach: the extra threads come from the run's
/// budget; the methods must be safe to train concurrently, sharing only `training`, which they read).
/// A training error names the method's label ("training <label>: ..."); of several, the first in
/// method order. `stop` is checked before each method trains (Stopped() on a stop request).
template <class Interface, class Training>
Result<std::vector<std::unique_ptr<Interface>>> CreateAndTrain(const MethodRegistry<Interface>& registry,
                                                               const std::vector<MethodSpec>& specs,
                                                               const Training& training,
                                                               const StopToken& stop = StopToken(), int threads = 1) {
  std::vector<std::unique_ptr<Interface>> trained;
  for (const MethodSpec& m : specs) {
    PB_ASSIGN_OR_RETURN(std::unique_ptr<Interface> made, registry.Create(m.name, m.params));
    trained.push_back(std::move(made));
  }
  std::vector<Status> status(specs.size());
  ThreadBudget::ForEach(specs.size(), threads, [&](size_t k) {
    status[k] = stop.Check("training " + specs[k].label);
    if (status[k].ok()) status[k] = trained[k]->Train(training).WithContext("training " + specs[k].label);
  });
  for (const Status& s : status) PB_RETURN_IF_ERROR(s);
  return trained;
}

/// Runs a piece of work (training, data generation) at most once per planned experiment, on the first
/// worker that needs it; concurrent callers wait and all see the same status. Thread-safe.
class RunOnce {
 public:
  /// Runs `work` if no call has run it yet; returns its status (also on every later call). Work that
  /// fails after a stop request (`stop`, the trial's WorkerContext::stop()) is not kept: it was given
  /// up, not done, and a later call runs it again.
  Status Run(const std::function<Status()>& work, const StopToken& stop = StopToken()) const {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {  // another worker is running it: lend our thread while we wait
      const ThreadBudget::Lend lend;
      lock.lock();
    }
    if (!done_) {
      status_ = work();
      done_ = status_.ok() || !stop.stop_requested();
    }
    return status_;
  }

 private:
  mutable std::mutex mutex_;
  mutable bool done_ = false;
  mutable Status status_;
};

}  // namespace perceptbench::experiments
