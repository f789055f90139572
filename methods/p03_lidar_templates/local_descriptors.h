// The local-descriptor baselines of paper p03 (Sec. III-B/C, V-B.2/3), used "as global features":
//   p03_spin_images: spin images (Johnson & Hebert, PAMI 1999) 16 x 16 bins over 5 m, at regions
//     30 cm apart, Johnson-Hebert similarity, K = 3 nearest training regions, majority vote.
//   p03_fpfh: FPFH (Rusu et al., ICRA 2009; pcl::FPFHEstimationOMP, one thread) over 5 m spheres on
//     the cloud subsampled to 30 cm, histogram intersection, K = 3, majority vote.
// The paper's lengths (5 m, 30 cm) are Velodyne-scale. Their defaults here are 0 = "from the training
// data" (support / radius = median bounding-box diagonal of the training segments, spacing = support
// x 0.06 as the paper's 0.3 m / 5 m), so the methods work at any scale; the p03 experiments set the
// paper's 5.0 / 0.3 explicitly. Normals: k nearest neighbours (the paper used the range-image grid,
// which unorganised segments do not have).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/object_classifier.h"
#include "methods/p03_lidar_templates/local_regions.h"

namespace perceptbench {

/// Spin-image grid: 16 x 16 bins (Sec. V-B.2). Fixed at compile time (pcl::Histogram<N>).
inline constexpr int kP03SpinImageWidth = 16;
/// Values per stored spin image: (16 + 1) alpha x (16 + 1) beta (PCL's bilinear layout adds the
/// border row and column).
inline constexpr int kP03SpinImageValues = (kP03SpinImageWidth + 1) * (kP03SpinImageWidth + 1);

struct SpinImagesParams {
  /// Width of the image, metres: alpha (radial) in [0, support_m], beta (along the normal) in
  /// [-support_m / 2, support_m / 2] (Johnson-Hebert layout: "16x16 grid spanning 5 m in width and
  /// height"). Paper: 5.0. 0 = median bounding-box diagonal of the training segments.
  double support_m = 0.0;
  /// Distance between region centres, metres. Paper: 0.3. 0 = support x 0.06 (the paper's ratio).
  double keypoint_spacing_m = 0.0;
  /// At most this many regions per object, a seeded random subset (Sec. III-B "a subset of randomly
  /// sampled vertices"; the paper's 26,000 images / 374 objects is ~70 per object; 32 keeps the
  /// conformance suite fast, experiments may set 70). 0 = all.
  int max_keypoints = 32;
  /// Neighbours for each point's normal (PCA); not in the paper (range-image grid normals there).
  int normal_k = 10;
  /// Nearest training regions per test region (Sec. V-B.2: K = 3 was best).
  int k = 3;
  /// Johnson-Hebert similarity C = atanh(R)^2 - lambda / (N - 3) over the N bins both images fill.
  /// p03 gives no lambda; 3 as in Johnson & Hebert's experiments.
  double lambda = 3.0;
  /// Fewer finite points fail the sample (a choice).
  int min_points = 10;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("support_m", support_m);
    f("keypoint_spacing_m", keypoint_spacing_m);
    f("max_keypoints", max_keypoints);
    f("normal_k", normal_k);
    f("k", k);
    f("lambda", lambda);
    f("min_points", min_points);
  }
};

struct FpfhParams {
  /// pcl::FPFHEstimation search radius, metres. Paper: 5.0 ("spherical regions of 5 m radius").
  /// 0 = median bounding-box diagonal of the training segments.
  double radius_m = 0.0;
  /// Subsampling of the cloud the FPFH is computed on, metres. Paper: 0.3. 0 = radius x 0.06.
  double subsample_spacing_m = 0.0;
  /// At most this many regions (FPFH centres) per object, a seeded random subset. 0 = all.
  int max_keypoints = 32;
  int normal_k = 10;  // as SpinImagesParams::normal_k
  int k = 3;          // Sec. V-B.3: k = 3
  int min_points = 10;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("radius_m", radius_m);
    f("subsample_spacing_m", subsample_spacing_m);
    f("max_keypoints", max_keypoints);
    f("normal_k", normal_k);
    f("k", k);
    f("min_points", min_points);
  }
};

/// Johnson-Hebert spin-image similarity (PAMI 1999, Sec. 3.1) over the bins where both images are
/// non-zero: C = atanh(R)^2 - lambda / (N - 3), R the linear correlation of those N bins. R <= 0
/// contributes 0 to the first term (no positive correlation); N <= 3 gives -infinity.
double SpinImageSimilarity(const std::vector<float>& a, const std::vector<float>& b, double lambda);
/// Histogram intersection sum_i min(a_i, b_i) (REQUIRES equal sizes, checked).
double HistogramIntersection(const std::vector<float>& a, const std::vector<float>& b);

/// Shared train / vote logic of the two baselines.
class P03LocalVoteClassifier : public ObjectClassifier {
 public:
  Status Train(const std::vector<LabeledSample>& training) override;
  /// Stages "descriptor" (input check, normals, regions, descriptors) and "search" (K-NN + vote).
  /// Ranking: every trained label by region votes (score = vote fraction), ties by label.
  ClassificationResult Classify(const Sample& sample) const override;

  /// The region descriptors of one sample at the resolved scale (after Train; exposed for tests).
  Result<std::vector<std::vector<float>>> Describe(const Sample& sample) const;
  /// Resolved lengths after Train: (support or radius, spacing), metres.
  double resolved_support_m() const { return support_m_; }
  double resolved_spacing_m() const { return spacing_m_; }

 protected:
  struct Common {
    int max_keypoints, normal_k, k, min_points;
  };
  virtual Common common() const = 0;
  /// (support, spacing) from the params; 0 where the params say "from the training data".
  virtual std::pair<double, double> configured_scale() const = 0;
  virtual Result<std::vector<std::vector<float>>> DescribeRegions(const p03::OrientedRegions& regions,
                                                                  const std::string& sample_id, double support_m) const = 0;
  virtual double Similarity(const std::vector<float>& a, const std::vector<float>& b) const = 0;
  Result<std::vector<std::vector<float>>> DescribeAt(const p03::Cloud& segment, const Sample& sample, double support_m,
                                                     double spacing_m) const;

 private:
  p03::RegionVoteDatabase database_;
  double support_m_ = 0.0;
  double spacing_m_ = 0.0;
};

class SpinImagesClassifier final : public P03LocalVoteClassifier {
 public:
  static constexpr const char* kName = "p03_spin_images";
  static Result<std::unique_ptr<ObjectClassifier>> Create(const nlohmann::json& params);
  explicit SpinImagesClassifier(const SpinImagesParams& params);
  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;

 protected:
  Common common() const override;
  std::pair<double, double> configured_scale() const override;
  Result<std::vector<std::vector<float>>> DescribeRegions(const p03::OrientedRegions& regions,
                                                          const std::string& sample_id, double support_m) const override;
  double Similarity(const std::vector<float>& a, const std::vector<float>& b) const override;

 private:
  SpinImagesParams params_;
};

class FpfhClassifier final : public P03LocalVoteClassifier {
 public:
  static constexpr const char* kName = "p03_fpfh";
  static Result<std::unique_ptr<ObjectClassifier>> Create(const nlohmann::json& params);
  explicit FpfhClassifier(const FpfhParams& params);
  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;

 protected:
  Common common() const override;
  std::pair<double, double> configured_scale() const override;
  Result<std::vector<std::vector<float>>> DescribeRegions(const p03::OrientedRegions& regions,
                                                          const std::string& sample_id, double support_m) const override;
  double Similarity(const std::vector<float>& a, const std::vector<float>& b) const override;

 private:
  FpfhParams params_;
};

}  // namespace perceptbench
