// Paper p01 Sec. III-C and IV-B steps 4-6: the set of CRH roll peaks of one candidate view, each
// refined by ICP, pruned after the refinement ("a set of orientations that can be pruned in a
// subsequent test"). The test is the ranking criterion of step 6: inliers of the refined alignment
// at 2 x voxel, counted on the observation.
//
// Frames: the view's points are in the training view's camera frame, the observation in the sensor
// frame of the sample (metres); T_scene_view maps the first into the second.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "methods/api/serial_kdtree.h"
#include "methods/common/icp.h"

namespace perceptbench::p01 {

/// One candidate's view and its anchor regions.
struct RollCandidate {
  const pcl::PointCloud<pcl::PointXYZ>* view_points = nullptr;  // view camera frame, metres, finite
  const SerialKdTree<pcl::PointXYZ>* view_tree = nullptr;       // over view_points
  Eigen::Vector3d scene_centroid = Eigen::Vector3d::Zero();     // matched observed region, z > 0
  Eigen::Vector3d view_centroid = Eigen::Vector3d::Zero();      // matched view region, z > 0
};

/// The kept roll of a candidate after every peak was refined.
struct RefinedRoll {
  Eigen::Isometry3d T_scene_view = Eigen::Isometry3d::Identity();  // CRH alignment, then ICP
  double roll_rad = 0.0;  // the kept peak
  size_t peak = 0;        // its index in the peak list (0 = the highest peak)
  int inliers = -1;       // observed points with an aligned view point within the inlier distance
  int view_inliers = -1;  // aligned view points with an observed point within it (tie-break)
  IcpOutcome icp;         // the kept peak's ICP run
  std::vector<IcpOutcome> runs;  // every peak's ICP run, in peak order
};

/// Points of `source` (after `T`) with a neighbour in `tree` within `distance` metres.
int CountInliers(const pcl::PointCloud<pcl::PointXYZ>& source, const Eigen::Matrix4f& T,
                 const SerialKdTree<pcl::PointXYZ>& tree, double distance);

/// Aligns the candidate's view by every roll of `rolls` (RollAlignment), refines each alignment by
/// point-to-point ICP onto `scene` with `criteria`, and keeps the roll with the most inliers at
/// `inlier_distance_m` (ties: more view inliers, then the earlier peak). An ICP run that stops not
/// finite keeps its CRH alignment. REQUIRES: rolls non-empty, candidate pointers and scene.tree set.
RefinedRoll RefineRollPeaks(const RollCandidate& candidate, const std::vector<double>& rolls,
                            const IcpTarget& scene, const IcpCriteria& criteria, double inlier_distance_m);

}  // namespace perceptbench::p01
