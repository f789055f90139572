// Shared machinery of the p03 local-descriptor baselines (spin images, FPFH; paper p03 Sec. III-B/C,
// V-B.2/3): oriented points, regions "30 cm apart", and the K-nearest-region vote. PCL-light header.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/object_classifier.h"
#include "methods/p03_lidar_templates/segment.h"

namespace perceptbench::p03 {

using NormalCloud = pcl::PointCloud<pcl::PointNormal>;

/// A segment's oriented points and its region centres.
struct OrientedRegions {
  /// Every finite point with a defined normal (k-nearest-neighbour PCA normal, flipped towards the
  /// sensor origin), sensor frame, metres.
  NormalCloud::Ptr surface;
  /// One real surface point per voxel of `spacing_m` (the one nearest the voxel's centroid): the
  /// cloud "subsampled to 30 cm spacing" of Sec. V-B.
  NormalCloud::Ptr subsampled;
  /// Region centres: indices into `subsampled`, all of them or a random subset of max_keypoints
  /// (Sec. III-B: "computed only at a subset of randomly sampled vertices"), ascending.
  std::vector<int> keypoints;
};

/// Builds the regions of a sensor-frame segment. The subset draw uses
/// Rng(StreamSeed(seed, method, "keypoints")). Errors (kInvalidInput, naming the sample): fewer than
/// 3 points with a defined normal.
Result<OrientedRegions> MakeOrientedRegions(const Cloud& segment, const std::string& method,
                                            const std::string& sample_id, double spacing_m, int normal_k,
                                            int max_keypoints, uint64_t seed);

/// Region descriptors of all training objects and the vote of Sec. V-B.2: each test region takes the
/// majority label of its K most similar training regions (ties: the label of the most similar of the
/// tied), the object takes the most common region label.
class RegionVoteDatabase {
 public:
  using Similarity = std::function<double(const std::vector<float>&, const std::vector<float>&)>;

  void Clear() { entries_.clear(); labels_.clear(); }
  void Add(const std::string& label, std::vector<std::vector<float>> descriptors);
  bool empty() const { return entries_.empty(); }
  size_t size() const { return entries_.size(); }

  /// Ranking: every trained label, by its number of region votes (score = votes / regions), ties
  /// by label; distance NaN, nearest_id empty. REQUIRES: !empty(), !test.empty() (checked).
  std::vector<LabelScore> Vote(const std::vector<std::vector<float>>& test, int k, const Similarity& similarity) const;

 private:
  struct Entry {
    int label;  // index into labels_
    std::vector<float> descriptor;
  };
  std::vector<Entry> entries_;
  std::vector<std::string> labels_;  // sorted, unique
};

/// Median of the bounding-box diagonals (metres) of `clouds`; 0 for none.
double MedianDiagonal(const std::vector<Cloud::Ptr>& clouds);

}  // namespace perceptbench::p03
