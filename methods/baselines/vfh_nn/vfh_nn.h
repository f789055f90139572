// pcl_vfh_nn: a baseline classifier. PCL's Viewpoint Feature Histogram (VFHEstimation, 308 bins;
// Rusu, Bradski, Thibaux, Hsu, "Fast 3D Recognition and Pose Using the Viewpoint Feature Histogram",
// IROS 2010) of the whole view, then the nearest training view by a histogram distance; the label
// ranking orders labels by their closest training view.
//
// Pipeline per cloud (sensor frame, metres): drop non-finite points -> pcl::VoxelGrid (centroid per
// voxel) -> pcl::NormalEstimation (radius search, normals flipped towards the sensor origin) -> drop
// points whose normal is undefined -> pcl::VFHEstimation with the viewpoint at the sensor origin.
// The nearest-neighbour search is an exact linear scan (training sets here are a few thousand views;
// exact search keeps the ranking deterministic and independent of FLANN's randomised trees).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/descriptor.h"
#include "methods/api/extraction_cache.h"
#include "methods/api/object_classifier.h"

namespace perceptbench {

/// Histogram distance for the nearest-neighbour search.
enum class HistogramMetric {
  kL1,         // sum_i |a_i - b_i|
  kChiSquare,  // sum_i (a_i - b_i)^2 / (a_i + b_i), bins with a_i + b_i = 0 skipped (flann::ChiSquareDistance)
  // 1 - sum_i min(a_i, b_i) / sum_i a_i: the histogram-intersection mismatch of paper p04 (Sec. IV-D, "histogram
  // intersection distance"). PCL's HIK_Norm and flann::HistIntersectionDistance give the similarity sum_i min;
  // dividing by the query's mass a makes it 0 for equal histograms and 1 for disjoint ones. Not symmetric
  // when the masses differ. A query of zero mass gives 0 against a zero-mass b, else 1.
  kHistogramIntersection,
};
/// Stable names: "l1", "chi_square", "histogram_intersection".
inline std::vector<std::pair<HistogramMetric, const char*>> EnumNames(HistogramMetric) {
  return {{HistogramMetric::kL1, "l1"},
          {HistogramMetric::kChiSquare, "chi_square"},
          {HistogramMetric::kHistogramIntersection, "histogram_intersection"}};
}

/// Distance between two histograms of equal length, `a` the query (REQUIRES a.size() == b.size(), checked).
double HistogramDistance(HistogramMetric metric, const std::vector<float>& a, const std::vector<float>& b);
/// The same over `bins` values at `a` and `b` (descriptor rows).
double HistogramDistance(HistogramMetric metric, const float* a, const float* b, size_t bins);

struct VfhNnParams {
  // ---- preprocessing ----
  /// pcl::VoxelGrid leaf size, metres; 0 disables downsampling. 5 mm as paper p01 (Aldoma et al.)
  /// uses for its views; Rusu 2010 does not give one.
  double voxel_leaf_m = 0.005;
  /// pcl::NormalEstimation search radius, metres; must exceed voxel_leaf_m. 3 x the 5 mm voxel (a
  /// choice: Rusu 2010 does not give the radius; large enough for ~25 neighbours at 5 mm spacing).
  double normal_radius_m = 0.015;
  /// Fewer usable points (finite, after downsampling, with a defined normal) fail the sample.
  /// pcl::VFHEstimation itself needs only 2; 20 (a choice) keeps the histograms meaningful.
  int min_points = 20;
  // ---- pcl::VFHEstimation (defaults are PCL 1.13's) ----
  /// Normalise each sub-histogram to sum 100 (PCL default true: invariance to the point count).
  bool normalize_bins = true;
  /// Normalise the shape-distribution distances by the largest centroid distance (PCL default false).
  bool normalize_distances = false;
  /// Fill the 45 shape-distribution bins (PCL default false: they stay 0).
  bool fill_size_component = false;
  // ---- nearest neighbour ----
  /// Chi-square as in PCL's VFH recognition tutorial (flann::ChiSquareDistance over a linear index).
  HistogramMetric metric = HistogramMetric::kChiSquare;

  /// Names the bad field.
  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("voxel_leaf_m", voxel_leaf_m);
    f("normal_radius_m", normal_radius_m);
    f("min_points", min_points);
    f("normalize_bins", normalize_bins);
    f("normalize_distances", normalize_distances);
    f("fill_size_component", fill_size_component);
    f("metric", metric);
  }
};

/// Number of VFH bins: f1, f2, f3 and the shape distribution 45 each, viewpoint 128.
inline constexpr int kVfhBins = 308;

/// The VFH of one view (kVfhBins values), computed as described at the top of this file. Errors
/// (kInvalidInput, message prefixed "pcl_vfh_nn: sample \"<id>\": "): null cloud, fewer than
/// params.min_points usable points; kInternal if PCL throws or yields a non-finite histogram.
/// `times` (may be null) receives the stages "sanitize", "downsample", "normals", "descriptor".
/// REQUIRES: params.Validate().ok() (checked).
Result<std::vector<float>> ComputeVfh(const Sample& sample, const VfhNnParams& params, StageTimes* times);

/// ComputeVfh as a descriptor extractor: one row of kVfhBins values. Name "pcl_vfh"; ParamsKey: the
/// preprocessing and VFHEstimation fields of the params (not the metric, which only the search uses).
class VfhExtractor final : public DescriptorExtractor {
 public:
  /// REQUIRES: params.Validate().ok() (checked).
  explicit VfhExtractor(const VfhNnParams& params);
  std::string Name() const override { return "pcl_vfh"; }
  std::string ParamsKey() const override;
  /// ComputeVfh(sample, params, times) (its errors and stages).
  Result<DescriptorPtr> Extract(const Sample& sample, StageTimes* times) const override;

 private:
  VfhNnParams params_;
};

class VfhNnClassifier final : public ObjectClassifier, public ExtractionCacheUser {
 public:
  static constexpr const char* kName = "pcl_vfh_nn";

  /// The registered factory: params from JSON (defaults for missing keys), validated.
  static Result<std::unique_ptr<ObjectClassifier>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit VfhNnClassifier(const VfhNnParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// One descriptor per training sample (through extractor()); any unusable sample fails the whole
  /// call (naming it).
  Status Train(const std::vector<LabeledSample>& training) override;
  /// Stages: the extractor's (ComputeVfh's, or none on a cache hit) plus "search". Ranking: every
  /// trained label once, by the distance to its closest training view (score = -distance), ties by
  /// label.
  ClassificationResult Classify(const Sample& sample) const override;
  /// Takes the VFHs from `cache` (ExtractionCacheUser).
  void UseExtractionCache(std::shared_ptr<ExtractionCache> cache) override;

  const VfhNnParams& params() const { return params_; }
  /// Where Train and Classify take every sample's VFH from (a VfhExtractor of params(), or a
  /// CachingExtractor around it).
  const DescriptorExtractor& extractor() const { return *extractor_; }

 private:
  struct Entry {
    std::string id;
    std::string label;
    DescriptorPtr descriptor;
  };

  VfhNnParams params_;
  std::shared_ptr<const DescriptorExtractor> extractor_;
  std::vector<Entry> database_;
};

}  // namespace perceptbench
