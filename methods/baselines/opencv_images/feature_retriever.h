// What the retrievers over OpenCV local features share (opencv_bf_ratio, vocabulary_tree): the
// detector of their params as an extractor, served from the run's extraction cache when given one, and
// the extraction of a labelled database.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/extraction_cache.h"
#include "methods/api/image_retriever.h"
#include "methods/api/local_features.h"
#include "methods/baselines/opencv_images/opencv_features.h"

namespace perceptbench {

class LocalFeatureRetriever : public ImageRetriever, public ExtractionCacheUser {
 public:
  void UseExtractionCache(std::shared_ptr<ExtractionCache> cache) override;

 protected:
  /// One labelled database image and its features.
  struct FeatureEntry {
    std::string label, id;
    std::shared_ptr<const LocalFeatures> features;
  };
  /// REQUIRES: choice.Validate().ok() (checked).
  explicit LocalFeatureRetriever(const OpenCvFeatureChoice& choice);
  /// Every image's features: InvalidInput naming Name() for no images and naming the sample for an
  /// empty label, or the extractor's error (which names the sample).
  Result<std::vector<FeatureEntry>> ExtractDatabase(const std::vector<LabeledSample>& database) const;
  /// The query's features; `times` gets the extractor's stages on a cache miss.
  Result<std::shared_ptr<const LocalFeatures>> ExtractQuery(const Sample& query, StageTimes* times) const {
    return extractor_->Extract(query, times);
  }

 private:
  std::shared_ptr<const Extractor<LocalFeatures>> extractor_;
};

}  // namespace perceptbench
