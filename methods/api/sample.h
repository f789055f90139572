// What every method receives: one observation (a view of an object, a segment, or a scene).
// PCL types are only forward-declared here; include <pcl/point_cloud.h> and <pcl/point_types.h>
// where the points are used.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"

namespace pcl {
struct PointXYZRGB;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace perceptbench {

/// One observation handed to a method. Only `cloud` is required; the rest is optional context.
///
/// Frames: `cloud` is in the sensor frame. For a camera (Kinect, rendered RGB-D) that is the OpenCV
/// camera frame (x right, y down, z forward, metres) with the sensor at the origin; for a LIDAR it is
/// the scanner's frame. Methods must not assume the cloud is clean: it may be organized, hold NaN
/// points, or carry a wrong is_dense flag; every method checks it at its boundary
/// (methods/api/input_check.h).
struct Sample {
  /// Stable id of the observation (e.g. "mug_03/view_017"); used in messages and as
  /// LabelScore::nearest_id when the sample is a training sample.
  std::string id;
  /// The points (shared, immutable). Null or empty is bad input, reported in the result's status.
  std::shared_ptr<const pcl::PointCloud<pcl::PointXYZRGB>> cloud;  // pcl::PointCloud<>::ConstPtr
  /// Optional images of the same view (empty when absent): RGB 8-bit, depth metres (0 = no return),
  /// and the intrinsics they were taken with. Pixel (u, v) is point (u, v) of `cloud` when the cloud
  /// is organized; an unorganized cloud holds the returns of those pixels.
  RgbImage rgb;
  DepthImage depth;
  std::optional<CameraIntrinsics> intrinsics;
  /// Optional sensor pose in a gravity-aligned world frame (z up, metres) when the caller knows it
  /// (p03's ICP 2D / 2.5D align in x, y, yaw; p01's table plane). T_world_sensor maps cloud points to
  /// the world frame.
  std::optional<Pose> T_world_sensor;
  /// Optional height of the ground / support plane in the world frame (z, metres) when known
  /// (p03: "ground height known"). Meaningful only with T_world_sensor.
  std::optional<double> ground_z_m;
  /// Seed for any random draw a method makes on this sample. The caller derives it from the
  /// experiment seed and the trial id (StreamSeed(experiment_seed, trial_id, "method")); a method
  /// draws from Rng(StreamSeed(seed, Name(), purpose)), never from a global or time-based source.
  uint64_t seed = 0;
};

/// A training sample for classification: an observation and its class label (CadModel::category or
/// the dataset's class name). Labels are compared as exact strings.
struct LabeledSample {
  Sample sample;
  std::string label;
};

}  // namespace perceptbench
