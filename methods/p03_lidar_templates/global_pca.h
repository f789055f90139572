// p03_global_pca: the Global PCA baseline of paper p03 (Sec. III-A): the feature
// [lambda_min(Cov_xy), lambda_max(Cov_xy), Var(z)] of the whole segment, then K nearest neighbours
// with K = 1 (Sec. V-B.1) under the Euclidean distance (the paper names no other; no feature scaling).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/object_classifier.h"
#include "methods/p03_lidar_templates/segment.h"

namespace perceptbench {

struct GlobalPcaParams {
  /// Fewer finite points fail the sample. A choice: a 2x2 covariance needs 3 points to be non-degenerate.
  int min_points = 3;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("min_points", min_points);
  }
};

/// [smallest, largest eigenvalue of the 2x2 covariance of (x, y), variance of z], m^2, population
/// (1/N) moments. z is the world z (ground normal) when the segment is in the world frame
/// (p03::PrepareSegment). REQUIRES: non-empty cloud (checked).
std::array<double, 3> GlobalPcaFeature(const p03::Cloud& cloud);

class GlobalPcaClassifier final : public ObjectClassifier {
 public:
  static constexpr const char* kName = "p03_global_pca";

  static Result<std::unique_ptr<ObjectClassifier>> Create(const nlohmann::json& params);
  explicit GlobalPcaClassifier(const GlobalPcaParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  Status Train(const std::vector<LabeledSample>& training) override;
  /// Stages "descriptor" (input check + feature) and "search". Ranking: every trained label by its
  /// nearest training feature (distance in m^2 feature units; score = -distance), ties by label.
  ClassificationResult Classify(const Sample& sample) const override;

 private:
  struct Entry {
    std::string id;
    std::string label;
    std::array<double, 3> feature;
  };
  GlobalPcaParams params_;
  std::vector<Entry> database_;
};

}  // namespace perceptbench
