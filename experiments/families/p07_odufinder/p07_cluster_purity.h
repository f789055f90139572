// The keypoint over-segmentation against the true masks (p07_shelf, cluster_purity; beyond the paper):
// which product each clustered keypoint lies on, per queried cluster (>= s_cluster keypoints).
#pragma once

#include <cstdint>
#include <vector>

#include "datasets/core/rendered_view.h"
#include "methods/p07_odufinder/over_segmentation.h"

namespace perceptbench::experiments::p07 {

/// A cluster counts as merged when a second product holds at least this share of its keypoints, and a
/// product as covered by a cluster whose majority it is at least this purity (choices of ours: the
/// paper measures neither; a fifth of the votes from another product is what a reader would call a
/// merge, and 0.8 leaves a covered product four fifths of its cluster's votes).
inline constexpr double kMergedShare = 0.2;
inline constexpr double kCoveredPurity = 0.8;

struct ClusterPurity {
  int clustered = 0;  // keypoints in queried clusters
  int majority = 0;   // of those, on their cluster's majority product
  int merged = 0;     // queried clusters in which a second product holds >= kMergedShare of the keypoints
  int covered = 0;    // products that are the majority of a queried cluster of purity >= kCoveredPurity
};

/// Keypoint i at `uv[i]` (pixels of `mask`'s image, clamped to it) is in cluster `cluster[i]`; it lies on
/// product k when mask holds first_product_id + k there, k < products (any other id: on none, which
/// counts against purity). Clusters of fewer than s_cluster keypoints are not queried and not counted.
ClusterPurity MeasureClusterPurity(const std::vector<perceptbench::p07::PointUv>& uv, const std::vector<int>& cluster, int s_cluster,
                                   const MaskImage& mask, uint16_t first_product_id, int products);

}  // namespace perceptbench::experiments::p07
