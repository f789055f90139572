// The classification loop every classification family shares: train each method once per training set
// (a fold, a condition, "every view"), on the first trial that needs it, then classify each test sample
// with every trained method, timed. Families keep only what differs: where the training samples come
// from and which row fields they write.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/stop_token.h"
#include "experiments/families/method_specs.h"
#include "methods/api/method_registry.h"
#include "methods/api/object_classifier.h"

namespace perceptbench::experiments {

/// The trained classifiers of one training set, one per method, in the experiment's method order.
using ClassifierSet = std::vector<std::unique_ptr<ObjectClassifier>>;

/// Keyed, train-once sets of classifiers. Get(key, training) creates every method, trains it on
/// `training()` and keeps the set; concurrent callers of the same key wait for it, other keys train in
/// parallel. A failure (the training samples, creating or training a method) is kept for its key, so
/// every trial of that key reports the same status. Deterministic: a set depends only on its training
/// samples, never on which worker trained it. Thread-safe.
class TrainedClassifierSets {
 public:
  /// Creates method `m` (0 <= m < labels.size()), e.g. from a registry and the experiment's MethodSpec.
  using MakeMethod = std::function<Result<std::unique_ptr<ObjectClassifier>>(size_t m)>;
  /// The labelled training samples of one key.
  using MakeTraining = std::function<Result<std::vector<LabeledSample>>()>;

  /// `labels`: the methods' row labels (error messages say "training <label>"). `training_threads`:
  /// how many methods train at once at most (>= 1; the methods must then be safe to train
  /// concurrently, e.g. sharing only thread-safe caches); the extra threads come from the run's
  /// ThreadBudget (`--threads`), so fewer may be granted. A caller waiting for another worker's
  /// training lends its thread to it meanwhile.
  TrainedClassifierSets(std::vector<std::string> labels, MakeMethod make, int training_threads = 1);

  /// The set of `key`, trained on its first call. A training error says "training <label>" plus
  /// `context` when not empty (e.g. " (fold 3)"); the first failing method in method order is the one
  /// reported. `stop` (the trial's WorkerContext::stop(), which `training` should poll too) is checked
  /// before the training samples are made and before each method trains: on a stop request Get
  /// returns Stopped() and keeps nothing for `key`, so a later Get trains it anew.
  Result<const ClassifierSet*> Get(const std::string& key, const MakeTraining& training,
                                   const std::string& context = "", const StopToken& stop = StopToken()) const;

  /// Frees the set of `key` (its memory) once no trial needs it again; a later Get trains it anew.
  void Release(const std::string& key) const;

 private:
  struct Entry {
    std::mutex mutex;
    bool done = false;
    Status status;
    ClassifierSet methods;
  };
  Status Train(const std::vector<LabeledSample>& training, const std::string& context, const StopToken& stop,
               ClassifierSet* out) const;

  std::vector<std::string> labels_;
  MakeMethod make_;
  int training_threads_;
  mutable std::mutex map_mutex_;
  mutable std::map<std::string, std::shared_ptr<Entry>> entries_;
};

/// Applied to each method MethodsFromSpecs creates, before it trains (e.g. handing it a per-run
/// descriptor cache).
using DecorateMethod = std::function<void(ObjectClassifier* method)>;

/// `spec` created from `registry`, then passed to `decorate` when it is set.
Result<std::unique_ptr<ObjectClassifier>> CreateDecorated(const MethodRegistry<ObjectClassifier>& registry,
                                                          const MethodSpec& spec, const DecorateMethod& decorate);

/// The MakeMethod of an experiment's `methods:` list: method m is specs[m] created from `registry`
/// and passed to `decorate` when it is set. `Spec` is MethodSpec or a family's entry type derived
/// from it. `registry` and `specs` are held by reference and must outlive the sets (a plan's own
/// members).
template <class Spec>
TrainedClassifierSets::MakeMethod MethodsFromSpecs(const MethodRegistry<ObjectClassifier>& registry,
                                                   const std::vector<Spec>& specs, DecorateMethod decorate = nullptr) {
  static_assert(std::is_base_of_v<MethodSpec, Spec>, "a method spec is a MethodSpec");
  return [&registry, &specs, decorate = std::move(decorate)](size_t m) {
    return CreateDecorated(registry, specs[m], decorate);
  };
}

/// One classification of one test sample: the method's result and its wall-clock time.
struct TimedClassification {
  ClassificationResult result;
  double classify_ms = 0.0;  // wall clock of the Classify call, milliseconds

  bool ok() const { return result.status.ok(); }
  /// The 1-based rank of `truth` in the ranking (1 = top), or -1 when it is not ranked.
  int TruthRank(const std::string& truth) const;
  bool Correct(const std::string& truth) const { return ok() && result.TopLabel() == truth; }
};

/// Classifies `sample` with `method`, timing the call.
TimedClassification ClassifyTimed(const ObjectClassifier& method, const Sample& sample);

}  // namespace perceptbench::experiments
