// Shared PCL preprocessing of a Sample's cloud: finite points -> voxel grid -> normals -> points with a
// defined normal. One translation unit (oriented_cloud.cpp) holds the PCL filter/normal code so each
// method's own TU includes only its feature header (compile time on 2 cores).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

#include "datasets/core/status.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// Preprocessing settings; methods copy them from their own (flat) Params.
struct OrientedCloudOptions {
  double voxel_leaf_m = 0.005;    // pcl::VoxelGrid leaf (centroid per voxel), metres; 0 = none
  double normal_radius_m = 0.015;  // pcl::NormalEstimation radius, metres; > voxel_leaf_m
  int min_points = 20;            // fewer usable points after any stage fail the sample; >= 3
};

/// The options of a method's flat Params that has the three fields voxel_leaf_m, normal_radius_m
/// and min_points (the PCL surface baselines, p01's recognizer and nearest-neighbour classifiers).
template <class P>
OrientedCloudOptions OrientedCloudOptionsFrom(const P& params) {
  OrientedCloudOptions options;
  options.voxel_leaf_m = params.voxel_leaf_m;
  options.normal_radius_m = params.normal_radius_m;
  options.min_points = params.min_points;
  return options;
}

/// The cloud as PointNormal (sensor frame, metres; normals unit length, flipped towards the sensor
/// origin, curvature from NormalEstimation), unorganized and dense. Points whose normal is undefined
/// (fewer than 3 neighbours within the radius) are dropped, since NaN normals silently break PCL
/// features (PCL #1239). Errors (kInvalidInput, message "<method>: sample \"<id>\": empty_input: ...
/// after <stage> ..."): null cloud, fewer than min_points finite points, or too few after
/// downsampling / after dropping undefined normals. kInternal if PCL throws.
/// `times` (may be null) receives "sanitize", "downsample" (when voxel_leaf_m > 0) and "normals".
/// REQUIRES: options valid (min_points >= 3, normal_radius_m > voxel_leaf_m >= 0), checked.
Result<pcl::PointCloud<pcl::PointNormal>::Ptr> MakeOrientedCloud(const Sample& sample, const std::string& method,
                                                                  const OrientedCloudOptions& options,
                                                                  StageTimes* times);

}  // namespace perceptbench
