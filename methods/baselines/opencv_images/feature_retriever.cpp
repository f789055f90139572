#include "methods/baselines/opencv_images/feature_retriever.h"

#include <utility>

#include "datasets/core/check.h"

namespace perceptbench {

LocalFeatureRetriever::LocalFeatureRetriever(const OpenCvFeatureChoice& choice)
    : extractor_(std::make_shared<const LocalFeatureExtractor>(
          std::shared_ptr<const LocalFeatureDetector>(MakeOpenCvDetector(choice)))) {}

void LocalFeatureRetriever::UseExtractionCache(std::shared_ptr<ExtractionCache> cache) {
  PB_CHECK(cache != nullptr);
  extractor_ = WithCache(extractor_, cache);
}

Result<std::vector<LocalFeatureRetriever::FeatureEntry>> LocalFeatureRetriever::ExtractDatabase(
    const std::vector<LabeledSample>& database) const {
  if (database.empty()) return InvalidInput(Name() + ": no database images");
  std::vector<FeatureEntry> entries;
  entries.reserve(database.size());
  for (const LabeledSample& s : database) {
    if (s.label.empty()) return InvalidInput(Name() + ": sample \"" + s.sample.id + "\" has no label");
    Result<std::shared_ptr<const LocalFeatures>> f = extractor_->Extract(s.sample, nullptr);
    if (!f.ok()) return f.status();
    entries.push_back({s.label, s.sample.id, std::move(f).value()});
  }
  return entries;
}

}  // namespace perceptbench
