#include "experiments/families/p15_vosch/p15_descriptor_cache.h"

#include <algorithm>

#include "datasets/core/params_codec.h"
#include "experiments/runner/thread_budget.h"
#include "methods/p15_vosch/vosch_classifier.h"

namespace perceptbench::experiments::p15 {

namespace vp = perceptbench::p15;

DescriptorCache::DescriptorCache(size_t max_bytes) {
  ExtractionCache::Options options;
  options.max_bytes = max_bytes;
  cache_ = std::make_shared<ExtractionCache>(options);
}

Result<DescriptorCache::ViewPtr> DescriptorCache::View(const Sample& sample, const VoschFeatureParams& features,
                                                       const std::string& method) {
  // The method name is not part of the key (the view does not depend on it), so errors name the
  // first caller: a failed view fails every p15 method alike.
  return cache_->Get(vp::VoxelViewExtractor(features, method), sample, nullptr);
}

Result<DescriptorCache::RowsPtr> DescriptorCache::TrainingRows(const Sample& sample,
                                                               const VoschFeatureParams& features,
                                                               DescriptorKind kind, const ColorThresholds& thresholds,
                                                               const BlockSpec* blocks, const std::string& method) {
  auto views = WithCache<VoxelizedView>(std::make_shared<const vp::VoxelViewExtractor>(features, method), cache_);
  return cache_->Get(vp::TrainingRowsExtractor(views, kind, thresholds, blocks), sample, nullptr);
}

Status DescriptorCache::Prefetch(const std::vector<LabeledSample>& samples,
                                 const std::vector<VoschFeatureParams>& features, int threads, const StopToken& stop) {
  if (samples.empty() || features.empty()) return Status::Ok();
  const size_t total = samples.size() * features.size();
  // Extra threads only from the run's budget (--threads is the ceiling, runner/thread_budget.h).
  ThreadBudget::ForEach(total, threads, [&](size_t k) {
    if (stop.stop_requested()) return;
    (void)View(samples[k % samples.size()].sample, features[k / samples.size()], "p15 descriptor cache");
  });
  return stop.Check("computing the training views' descriptors");
}

DecorateMethod HandCache(std::shared_ptr<DescriptorCache> cache) {
  if (!cache) return nullptr;
  return [cache = std::move(cache)](ObjectClassifier* method) {
    HandExtractionCache(method, cache->extraction_cache());
  };
}

namespace {

// The p15 classifier `name` made from `params` by its registered factory, or null.
std::unique_ptr<ObjectClassifier> MakeP15Classifier(const std::string& name, const nlohmann::json& params) {
  for (const auto& [kind, unused] : EnumNames(DescriptorKind{})) {
    (void)unused;
    for (vp::ClassifierKind c : {vp::ClassifierKind::kLsm, vp::ClassifierKind::kSvm}) {
      if (vp::MethodName(kind, c) != name) continue;
      auto made = c == vp::ClassifierKind::kLsm ? vp::VoschClassifier::CreateLsm(kind, params)
                                                : vp::VoschClassifier::CreateSvm(kind, params);
      return made.ok() ? std::move(made).value() : nullptr;
    }
  }
  return nullptr;
}

}  // namespace

std::vector<VoschFeatureParams> FeatureParamsOf(const std::vector<MethodEntry>& methods) {
  std::vector<VoschFeatureParams> out;
  std::vector<std::string> keys;
  for (const auto& m : methods) {
    const std::unique_ptr<ObjectClassifier> made = MakeP15Classifier(m.name, m.params);
    if (!made) continue;
    const VoschFeatureParams& f = static_cast<const vp::VoschClassifier&>(*made).feature_params();
    const std::string key = params::ToJson(f).dump();
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    keys.push_back(key);
    out.push_back(f);
  }
  return out;
}

}  // namespace perceptbench::experiments::p15
