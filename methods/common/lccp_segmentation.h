// Table-top segmentation by local convexity: the points above the dominant plane (FindDominantPlane,
// the same plane and height band as SegmentTabletop) over-segmented into supervoxels
// (pcl::SupervoxelClustering, Papon et al., "Voxel Cloud Connectivity Segmentation", CVPR 2013), merged
// across convex adjacencies by pcl::LCCPSegmentation (Stein et al., "Object Partitioning using Local
// Convexity", CVPR 2014). A concave junction between two touching objects separates them where
// Euclidean clustering joins them.
//
// Frames: the input cloud in the camera frame (metres), organized or not; cluster indices index it.
// The result is a TabletopSegmentation (plane stage = the plane, cluster stage = supervoxels + LCCP).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "datasets/core/status.h"
#include "methods/common/tabletop_segmentation.h"

namespace perceptbench {

/// Defaults: PCL's LCCP example (examples/segmentation/example_lccp_segmentation.cpp, its values before
/// the command line), except min_cluster_points (the example keeps every segment).
struct LccpSegmentationParams {
  // pcl::SupervoxelClustering.
  double voxel_resolution_m = 0.0075;  // voxel edge, metres (example: 0.0075)
  double seed_resolution_m = 0.03;     // seed spacing, metres (example: 0.03)
  double color_importance = 0.0;       // example: 0 (geometry only)
  double spatial_importance = 1.0;     // example: 1
  double normal_importance = 4.0;      // example: 4
  bool single_camera_transform = false;  // depth-dependent voxel grid (example: off unless -tvoxel)
  int refine_iterations = 0;           // refineSupervoxels passes (example: none unless -refine, then 2)
  // pcl::LCCPSegmentation.
  double concavity_tolerance_deg = 10.0;  // concave edges flatter than this count as convex (example: 10)
  bool smoothness_check = true;           // example: setSmoothnessCheck(true, ...)
  double smoothness_threshold = 0.1;      // step tolerance, in voxel resolutions (example: 0.1)
  int k_factor = 0;                       // extended convexity: 0 off (example), 1 on (-ec)
  bool sanity_check = false;              // singular-connection criterion (example: off unless -sc)
  int min_segment_size = 0;               // LCCP merges smaller segments, in supervoxels (example: 0)
  int min_cluster_points = 150;           // segments with fewer input points are dropped
                                          // (TabletopSegmentationParams' 150; the example keeps all)

  /// InvalidInput naming the field ("LccpSegmentationParams.seed_resolution_m: ...").
  Status Validate() const;
};

/// Segments `cloud`: the dominant plane and height band by `table` (its cluster fields are not used),
/// the objects by supervoxels + LCCP. Errors (InvalidInput): bad params, fewer than 100 finite points,
/// or no plane found.
Result<TabletopSegmentation> SegmentLccp(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                                         const TabletopSegmentationParams& table, const LccpSegmentationParams& params);

}  // namespace perceptbench
