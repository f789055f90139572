#include "experiments/evaluators/manhattan_metrics.h"

#include <algorithm>
#include <Eigen/LU>
#include <cmath>

namespace perceptbench {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

double RotationAngleRad(const Eigen::Matrix3d& M) {
  return std::acos(std::clamp((M.trace() - 1.0) / 2.0, -1.0, 1.0));
}

std::array<Eigen::Matrix3d, 24> MakeCubeRotations() {
  std::array<Eigen::Matrix3d, 24> out;
  int n = 0;
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (const auto& perm : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
      for (int c = 0; c < 3; ++c) P(perm[c], c) = (signs >> c) & 1 ? -1.0 : 1.0;
      if (P.determinant() > 0.0) out[n++] = P;
    }
  }
  return out;
}

}  // namespace

const std::array<Eigen::Matrix3d, 24>& CubeRotations() {
  static const std::array<Eigen::Matrix3d, 24> rotations = MakeCubeRotations();
  return rotations;
}

ManhattanError ManhattanFrameError(const Eigen::Matrix3d& R_gt, const Eigen::Matrix3d& R_est) {
  ManhattanError error;
  double best = 1e9;
  const Eigen::Matrix3d M = R_gt.transpose() * R_est;
  for (int i = 0; i < 24; ++i) {
    const double angle = RotationAngleRad(M * CubeRotations()[i]);
    if (angle < best) {
      best = angle;
      error.symmetry = i;
    }
  }
  const Eigen::Matrix3d D = M * CubeRotations()[error.symmetry];
  error.angle_deg = best * kDegPerRad;
  const double yaw = std::atan2(D(1, 0), D(0, 0)) * kDegPerRad;
  error.pitch_deg = std::abs(std::asin(std::clamp(-D(2, 0), -1.0, 1.0)) * kDegPerRad);
  error.roll_deg = std::abs(std::atan2(D(2, 1), D(2, 2)) * kDegPerRad);
  error.yaw_mod90_deg = std::abs(std::remainder(yaw, 90.0));
  return error;
}

}  // namespace perceptbench
