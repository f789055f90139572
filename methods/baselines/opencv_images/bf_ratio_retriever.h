// opencv_bf_ratio: image retrieval by brute-force descriptor matching with Lowe's ratio test (Lowe
// 2004, Sec. 7.1), the baseline of p07 / p11's vocabulary trees. Each query descriptor is matched to
// its two nearest descriptors in each database image (cv::BFMatcher; L2 for SIFT, Hamming for the
// binary ones) and counts as a match to that image when d1 < ratio x d2. The ratio test runs per
// database image rather than over the whole database, so several views of one object do not make
// each other's matches ambiguous. An image's score is its match count; a label's score is that of its
// best image (nearest_id), ties by label.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/baselines/opencv_images/feature_retriever.h"
#include "methods/baselines/opencv_images/opencv_features.h"

namespace perceptbench {

struct BfRatioParams {
  OpenCvFeatureChoice detector;  // keys detector.features, detector.sift.*, ...
  double ratio = 0.8;            // Lowe 2004 Sec. 7.1: rejects 90% of false matches, < 5% of correct ones

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("detector", detector);
    f("ratio", ratio);
  }
};

class BfRatioRetriever final : public LocalFeatureRetriever {
 public:
  static constexpr const char* kName = "opencv_bf_ratio";

  static Result<std::unique_ptr<ImageRetriever>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit BfRatioRetriever(const BfRatioParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  Status Train(const std::vector<LabeledSample>& database) override;
  /// Stages: image, features (on a cache miss), matching.
  RetrievalResult Query(const Sample& query) const override;

 private:
  BfRatioParams params_;
  std::vector<FeatureEntry> database_;
};

}  // namespace perceptbench
