// Table-top segmentation (Rusu et al., "Close-range scene segmentation and reconstruction of 3D point
// cloud maps for mobile manipulation in domestic environments", IROS 2009; p01 Sec. IV-B, p15
// Sec. VI-C3): dominant plane extraction (RANSAC, PCL SACSegmentation), the points above it, and
// Euclidean clustering (PCL EuclideanClusterExtraction); each cluster is one object candidate. The
// papers give no numbers for this stage; every threshold is a named, documented parameter, and a
// family sets the values its experiments use (defaults: p01's).
//
// Frames: the input cloud is in the camera frame (x right, y down, z forward, metres), organized or
// not; cluster indices index the input cloud (for an organized cloud: row-major pixel index).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <chrono>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench {

/// How the height of a point above the fitted plane is computed. The two agree to ~1e-7 m; a point that
/// close to min_height_m or max_height_m can fall on either side, so each family keeps the arithmetic
/// its results were measured with.
enum class PlaneHeightArithmetic {
  kDouble,  // the plane normalised in double precision, heights in double (p01)
  kFloat,   // PCL's single-precision plane coefficients as fitted, heights in float (p15)
};

struct TabletopSegmentationParams {
  double plane_distance_m = 0.01;   // RANSAC inlier distance of the dominant plane (PCL tabletop tutorials: 1 cm)
  int plane_max_iterations = 500;   // RANSAC iterations (p01: 500; p15: 200; neither paper gives one)
  int plane_fit_stride = 4;         // RANSAC fits the plane on every n-th finite point (inliers use all; p15: 1)
  bool optimize_plane = true;       // refit the plane to its inliers (PCL setOptimizeCoefficients, its default)
  PlaneHeightArithmetic height_arithmetic = PlaneHeightArithmetic::kDouble;  // p15: kFloat
  double min_height_m = 0.01;       // object points lie more than this above the plane (its noisy band)
  double max_height_m = 0.6;        // ... and at most this above it (the room above the table; p15: infinity)
  double cluster_tolerance_m = 0.02;  // Euclidean clustering distance (PCL cluster-extraction tutorial: 2 cm)
  int min_cluster_points = 150;     // smaller clusters are noise (points of the input cloud; p15: 50)
  int max_cluster_points = 400000;  // larger clusters are dropped (p15: INT_MAX, i.e. none)

  /// InvalidInput naming the field ("TabletopSegmentationParams.min_height_m: ...").
  Status Validate() const;
};

struct TabletopSegmentation {
  /// Dominant plane n . x + d = 0 (camera frame), n unit and oriented towards the camera (d > 0).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  int plane_inliers = 0;                   // finite input points within plane_distance_m of the plane
  std::vector<std::vector<int>> clusters;  // input-cloud indices, each ascending; largest cluster first
  double plane_ms = 0.0, cluster_ms = 0.0;  // wall time of the two stages
};

/// Milliseconds of steady clock from `start` to now (the segmenters' stage times).
inline double ElapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// Puts `clusters` in TabletopSegmentation's order: each ascending, largest first (stable for ties).
void OrderClusters(std::vector<std::vector<int>>* clusters);

/// The first stage alone: the dominant plane and the points above it, for segmenters that group those
/// points another way (lccp_segmentation.h).
struct DominantPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // as TabletopSegmentation::normal
  double d = 0.0;
  int plane_inliers = 0;
  std::vector<int> above;  // input-cloud indices, ascending, of the points min_height_m < h <= max_height_m
  double plane_ms = 0.0;   // wall time
};

/// The result of a segmentation with `plane`'s plane stage filled in and no clusters yet.
TabletopSegmentation WithPlaneStage(const DominantPlane& plane);

/// The dominant plane of `cloud` by the params' plane and height fields (the cluster fields are not
/// used). Errors (InvalidInput): bad params, fewer than 100 finite points, or no plane found.
Result<DominantPlane> FindDominantPlane(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                                        const TabletopSegmentationParams& params);

/// Segments `cloud` (non-finite points are skipped; is_dense is not trusted). Errors (InvalidInput):
/// bad params, fewer than 100 finite points, or no plane found.
Result<TabletopSegmentation> SegmentTabletop(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                                             const TabletopSegmentationParams& params);

}  // namespace perceptbench
