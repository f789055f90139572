// Manhattan-frame error (p05, Olufs and Vincze, Fig. 8): a Manhattan frame is defined only up to the
// 24 proper symmetries of the cube (which axis is X, Y or Z and their signs), so an estimate is compared
// with the truth modulo them: error = min over P of angle(R_gt^T R_est P), the angle of a rotation M
// being acos((trace M - 1) / 2). R_gt and R_est are R_cam_world (columns: world X, Y, Z in the camera
// frame, methods/api/manhattan_estimator.h).
#pragma once

#include <Eigen/Core>
#include <array>

namespace perceptbench {

/// The 24 rotations that map the coordinate axes onto themselves (signed permutation matrices with
/// determinant +1), the identity first.
const std::array<Eigen::Matrix3d, 24>& CubeRotations();

struct ManhattanError {
  double angle_deg = 0.0;  // min over the 24 P of angle(R_gt^T R_est P), degrees, in [0, ~62.8]
  /// The residual D = R_gt^T R_est P of the best P as D = Rz(yaw) Ry(pitch) Rx(roll) about the world
  /// axes (Z up): absolute roll and pitch, and |yaw| folded modulo 90 degrees into [0, 45], degrees.
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_mod90_deg = 0.0;
  int symmetry = 0;  // index of the best P in CubeRotations()
};

/// The error of `R_est` against `R_gt` (both proper rotations).
ManhattanError ManhattanFrameError(const Eigen::Matrix3d& R_gt, const Eigen::Matrix3d& R_est);

}  // namespace perceptbench
