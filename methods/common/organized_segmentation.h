// Organized table-top segmentation with PCL's organized-cloud tools, as PCL's organized segmentation
// demo (apps/src/organized_segmentation_demo.cpp, Trevor et al., "Efficient organized point cloud
// segmentation with connected components", 2013) does it: integral-image normals, planes by
// OrganizedMultiPlaneSegmentation (optionally with the edge-aware plane comparator and the normals'
// depth-edge distance map) refined by segmentAndRefine, then the objects as connected components of
// OrganizedConnectedComponentSegmentation with a EuclideanClusterComparator over the pixels that are not
// plane. The dominant plane is the largest planar region; the object candidates are the pixels outside
// it in the same height band above it as SegmentTabletop's (TabletopSegmentationParams::min_height_m,
// max_height_m), so the three segmenters of the OSD family remove the table alike.
//
// Frames: the input cloud is organized (width x height pixels, camera frame, metres); cluster indices
// are row-major pixel indices. The result is a TabletopSegmentation (plane stage = normals + planes,
// cluster stage = connected components).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "datasets/core/status.h"
#include "methods/common/tabletop_segmentation.h"

namespace perceptbench {

/// Every default is the demo's value (its constructor and cloud callback) or, where the demo sets none,
/// PCL 1.13's own default; the source is beside each.
struct OrganizedSegmentationParams {
  // pcl::IntegralImageNormalEstimation, COVARIANCE_MATRIX (demo).
  double normal_max_depth_change = 0.02;  // setMaxDepthChangeFactor (demo: "well performing for tabletop objects")
  double normal_smoothing_px = 20.0;      // setNormalSmoothingSize, pixels (demo)
  // pcl::OrganizedMultiPlaneSegmentation.
  int plane_min_inliers = 10000;          // setMinInliers, points (demo)
  double plane_angular_deg = 3.0;         // setAngularThreshold, degrees (demo)
  double plane_distance_m = 0.02;         // setDistanceThreshold, metres at 1 m, scaled by z^2 inside MPS (demo)
  double plane_max_curvature = 0.001;     // setMaximumCurvature (PCL's constructor default; the demo sets none)
  bool edge_aware = true;                 // EdgeAwarePlaneComparator with the normals' distance map (the demo's
                                          // "edge aware" comparator); false: PCL's PlaneCoefficientComparator
  bool refine = true;                     // segmentAndRefine (demo: use_planar_refinement_ = true)
  // pcl::EuclideanClusterComparator over the non-plane pixels.
  double cluster_distance_m = 0.01;       // setDistanceThreshold(0.01, false): neighbouring pixels closer than this join
  bool cluster_depth_dependent = false;   // ... not scaled with depth (demo)
  int min_cluster_points = 1000;          // components with fewer points are dropped (demo: > 1000)

  /// InvalidInput naming the field ("OrganizedSegmentationParams.plane_min_inliers: ...").
  Status Validate() const;
};

/// Segments the organized `cloud`; `table` gives the height band of the object candidates above the
/// dominant plane (its other fields are not used). Errors (InvalidInput): bad params, an unorganized
/// cloud, fewer than 100 finite points, or no planar region of plane_min_inliers points.
Result<TabletopSegmentation> SegmentOrganized(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                                              const TabletopSegmentationParams& table,
                                              const OrganizedSegmentationParams& params);

}  // namespace perceptbench
