// Table-top segmentation of paper p01 (Aldoma, Vincze, Rusu, Sec. IV-B, after Rusu et al. [9]):
// dominant plane extraction (RANSAC, PCL SACSegmentation), the points above it, and Euclidean
// clustering (PCL EuclideanClusterExtraction); each cluster is one object to recognise. The paper
// gives no numbers for this stage; every threshold is a named, documented parameter.
//
// Frames: the input cloud is in the camera frame (x right, y down, z forward, metres), organized or
// not; cluster indices index the input cloud (for an organized cloud: row-major pixel index).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/spec/config_node.h"

namespace perceptbench::experiments::p01 {

struct TabletopSegmentationParams {
  double plane_distance_m = 0.01;   // RANSAC inlier distance of the dominant plane (PCL tabletop tutorials: 1 cm)
  int plane_max_iterations = 500;   // RANSAC iterations
  double min_height_m = 0.01;       // object points lie more than this above the plane (its noisy band)
  double max_height_m = 0.6;        // ... and at most this above it (ignore the room above the table)
  int plane_fit_stride = 4;         // RANSAC fits the plane on every n-th finite point (inliers use all)
  double cluster_tolerance_m = 0.02;  // Euclidean clustering distance (PCL cluster-extraction tutorial: 2 cm)
  int min_cluster_points = 150;     // smaller clusters are noise (points of the input cloud)
  int max_cluster_points = 400000;

  Status Validate() const;
};

struct TabletopSegmentation {
  /// Dominant plane n . x + d = 0 (camera frame), n unit and oriented towards the camera (d > 0).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  int plane_inliers = 0;
  std::vector<std::vector<int>> clusters;  // input-cloud indices, each ascending; largest cluster first
  double plane_ms = 0.0, cluster_ms = 0.0;  // wall time of the two stages
};

/// Segments `cloud` (non-finite points are skipped). Errors: bad params, fewer than 100 finite
/// points, or no plane found.
Result<TabletopSegmentation> SegmentTabletop(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                                             const TabletopSegmentationParams& params);

/// Wilson score interval for a binomial proportion (Wilson 1927; E. B. Wilson, "Probable inference,
/// the law of succession, and statistical inference", JASA 22): centre and half-width at z
/// (1.96 = 95%). successes <= n; n = 0 gives [0, 1].
struct WilsonInterval {
  double low = 0.0, high = 1.0;
};
WilsonInterval Wilson(int successes, int n, double z = 1.959963984540054);

/// Reads an experiment file's `segmentation:` block (every key optional: plane_distance_m,
/// plane_max_iterations, plane_fit_stride, min_height_m, max_height_m, cluster_tolerance_m,
/// min_cluster_points, max_cluster_points) over the values already in `params`, then validates them.
/// Errors name the file position. Shared by the p01 table-top and mOSD families.
Status ReadTabletopSegmentationParams(const ConfigNode& node, TabletopSegmentationParams* params);

}  // namespace perceptbench::experiments::p01
