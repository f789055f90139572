// Timed sensor poses: what routes produce, odometry perturbs, TUM files hold and the trajectory
// metrics (experiments/evaluators/trajectory_metrics.h) compare.
//
// Frames: T_world_sensor maps sensor-frame points to the world (p_world = T * p_sensor), metres; for
// a camera the sensor frame is x right, y down, z forward. Times in seconds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "datasets/core/camera.h"

namespace perceptbench {

/// One pose at one time, stored as the TUM RGB-D format writes it (translation + unit quaternion),
/// so a file read and written again is unchanged bit for bit.
struct StampedPose {
  double timestamp_s = 0.0;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();            // metres, world frame
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();     // unit, R_world_sensor

  Pose pose() const {
    Pose T = Pose::Identity();
    T.linear() = rotation.normalized().toRotationMatrix();
    T.translation() = translation;
    return T;
  }
  static StampedPose FromPose(double timestamp_s, const Pose& T_world_sensor) {
    return {timestamp_s, T_world_sensor.translation(), Eigen::Quaterniond(T_world_sensor.linear()).normalized()};
  }
};

/// Poses in increasing time order.
using Trajectory = std::vector<StampedPose>;

}  // namespace perceptbench
