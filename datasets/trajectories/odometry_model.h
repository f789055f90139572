// Wheel odometry with the odometry motion model of Thrun, Burgard and Fox, Probabilistic Robotics
// (2005), Sec. 5.4: a relative motion (x, y, theta) -> (x', y', theta') is a rotation delta_rot1, a
// translation delta_trans and a rotation delta_rot2, each perturbed by zero-mean Gaussian noise whose
// variance mixes the motion's own rotation and translation through alpha1..alpha4 (Table 5.6,
// sample_motion_model_odometry; "sample(b)" draws from N(0, b), b a variance).
//
// Planar: poses are (x, y, theta) in the world's xy plane (metres, radians, theta about +z).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "datasets/core/rng.h"
#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench {

/// The four noise parameters. The book gives no values; the defaults are those of ROS amcl's
/// odom_alpha1..4 default (0.2 each), a moderately noisy wheeled base.
struct OdometryNoiseParams {
  double alpha1 = 0.2;  // rotation noise from rotation (rad^2 / rad^2)
  double alpha2 = 0.2;  // rotation noise from translation (rad^2 / m^2)
  double alpha3 = 0.2;  // translation noise from translation (m^2 / m^2)
  double alpha4 = 0.2;  // translation noise from rotation (m^2 / rad^2)
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("alpha1", alpha1);
    f("alpha2", alpha2);
    f("alpha3", alpha3);
    f("alpha4", alpha4);
  }
};

/// `a` (radians) wrapped to (-pi, pi], the convention of every planar heading here.
double WrapAngle(double a);

/// The three relative-motion parameters of an odometry reading (Table 5.6, lines 2-4). When the
/// translation is below 1e-9 m, delta_rot1 = 0 and delta_rot2 carries the whole turn.
struct OdometryDeltas {
  double rot1 = 0.0, trans = 0.0, rot2 = 0.0;  // radians, metres, radians
};
OdometryDeltas OdometryDeltasOf(const Eigen::Vector3d& odom_prev, const Eigen::Vector3d& odom_now);

/// sample_motion_model_odometry(u_t = (odom_prev, odom_now), x_prev): one draw of the new pose.
/// theta is wrapped to (-pi, pi].
Eigen::Vector3d SampleMotionModelOdometry(const Eigen::Vector3d& odom_prev, const Eigen::Vector3d& odom_now,
                                          const Eigen::Vector3d& x_prev, const OdometryNoiseParams& alphas,
                                          Rng& rng);

/// The planar (x, y, yaw of the sensor's forward axis) of a pose: for a camera frame (z forward) the
/// heading of its z axis, else of its x axis when `forward_is_z` is false.
Eigen::Vector3d PlanarPose(const Pose& T_world_sensor, bool forward_is_z = true);

/// What a noisy wheel odometer reports along `ground_truth`: the first pose is exact, then every step
/// (ground truth k-1 -> k, planar) is applied through SampleMotionModelOdometry to the previous
/// reading. Returns base poses at the ground-truth timestamps: z = 0, rotation = yaw about +z (x
/// forward). Draws come from Rng(stream_seed), e.g. StreamSeed(experiment seed, trial id, "odometry").
Trajectory SimulateOdometry(const Trajectory& ground_truth, const OdometryNoiseParams& alphas, uint64_t stream_seed,
                            bool forward_is_z = true);

}  // namespace perceptbench
