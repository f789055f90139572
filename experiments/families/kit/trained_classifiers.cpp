#include "experiments/families/kit/trained_classifiers.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "experiments/runner/thread_budget.h"

namespace perceptbench::experiments {

TrainedClassifierSets::TrainedClassifierSets(std::vector<std::string> labels, MakeMethod make, int training_threads)
    : labels_(std::move(labels)), make_(std::move(make)), training_threads_(std::max(1, training_threads)) {}

Result<const ClassifierSet*> TrainedClassifierSets::Get(const std::string& key, const MakeTraining& training,
                                                        const std::string& context, const StopToken& stop) const {
  std::shared_ptr<Entry> entry;
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    std::shared_ptr<Entry>& slot = entries_[key];
    if (!slot) slot = std::make_shared<Entry>();
    entry = slot;
  }
  std::unique_lock<std::mutex> lock(entry->mutex, std::try_to_lock);
  if (!lock.owns_lock()) {  // another worker trains this set: lend our thread while we wait
    const ThreadBudget::Lend lend;
    lock.lock();
  }
  if (!entry->done) {
    PB_RETURN_IF_ERROR(stop.Check("training" + context));
    Result<std::vector<LabeledSample>> samples = training();
    entry->status = samples.ok() ? Train(*samples, context, stop, &entry->methods) : samples.status();
    // A training given up on a stop request is not kept: its status says nothing about the set.
    if (!entry->status.ok() && stop.stop_requested()) return entry->status;
    entry->done = true;
  }
  if (!entry->status.ok()) return entry->status;
  return &entry->methods;
}

Status TrainedClassifierSets::Train(const std::vector<LabeledSample>& training, const std::string& context,
                                    const StopToken& stop, ClassifierSet* out) const {
  ClassifierSet methods;
  for (size_t m = 0; m < labels_.size(); ++m) {
    PB_ASSIGN_OR_RETURN(std::unique_ptr<ObjectClassifier> made, make_(m));
    methods.push_back(std::move(made));
  }
  // Methods train independently; `training_threads` of them at a time.
  std::vector<Status> trained(methods.size());
  ThreadBudget::ForEach(methods.size(), training_threads_, [&](size_t k) {
    if (!stop.stop_requested()) trained[k] = methods[k]->Train(training);  // else left untrained
  });
  if (stop.stop_requested()) return Stopped("training" + context);  // some methods may be untrained
  for (size_t k = 0; k < methods.size(); ++k) {
    if (!trained[k].ok()) return trained[k].WithContext("training " + labels_[k] + context);
  }
  *out = std::move(methods);
  return Status::Ok();
}

void TrainedClassifierSets::Release(const std::string& key) const {
  std::shared_ptr<Entry> entry;
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    auto it = entries_.find(key);
    if (it == entries_.end()) return;
    entry = it->second;
    entries_.erase(it);
  }
  std::lock_guard<std::mutex> lock(entry->mutex);  // waits for a training in progress
  entry->methods.clear();
}

Result<std::unique_ptr<ObjectClassifier>> CreateDecorated(const MethodRegistry<ObjectClassifier>& registry,
                                                          const MethodSpec& spec, const DecorateMethod& decorate) {
  PB_ASSIGN_OR_RETURN(std::unique_ptr<ObjectClassifier> made, registry.Create(spec.name, spec.params));
  if (decorate) decorate(made.get());
  return made;
}

int TimedClassification::TruthRank(const std::string& truth) const {
  for (size_t r = 0; r < result.ranking.size(); ++r) {
    if (result.ranking[r].label == truth) return static_cast<int>(r) + 1;
  }
  return -1;
}

TimedClassification ClassifyTimed(const ObjectClassifier& method, const Sample& sample) {
  TimedClassification out;
  const auto t0 = std::chrono::steady_clock::now();
  out.result = method.Classify(sample);
  out.classify_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace perceptbench::experiments
