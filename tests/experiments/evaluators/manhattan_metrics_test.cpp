#include "experiments/evaluators/manhattan_metrics.h"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <Eigen/Geometry>
#include <set>
#include <vector>

namespace perceptbench {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

Eigen::Matrix3d Rpy(double roll_deg, double pitch_deg, double yaw_deg) {
  return (Eigen::AngleAxisd(yaw_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kRadPerDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_deg * kRadPerDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(ManhattanMetrics, CubeRotationsAreTheTwentyFourDistinctProperSymmetries) {
  std::set<std::vector<int>> distinct;
  for (const Eigen::Matrix3d& P : CubeRotations()) {
    EXPECT_NEAR(P.determinant(), 1.0, 1e-12);
    EXPECT_TRUE((P * P.transpose()).isApprox(Eigen::Matrix3d::Identity()));
    std::vector<int> key;
    for (int i = 0; i < 9; ++i) key.push_back(int(P.data()[i]));
    distinct.insert(key);
  }
  EXPECT_EQ(distinct.size(), 24u);
  EXPECT_TRUE(CubeRotations()[0].isIdentity());
}

TEST(ManhattanMetrics, ErrorIsZeroUnderAll24Symmetries) {
  const Eigen::Matrix3d R_gt = Rpy(3.0, -20.0, 37.0);
  for (const Eigen::Matrix3d& P : CubeRotations()) {
    const ManhattanError e = ManhattanFrameError(R_gt, R_gt * P);
    EXPECT_NEAR(e.angle_deg, 0.0, 1e-5);
    EXPECT_NEAR(e.roll_deg, 0.0, 1e-6);
    EXPECT_NEAR(e.pitch_deg, 0.0, 1e-6);
    EXPECT_NEAR(e.yaw_mod90_deg, 0.0, 1e-6);
  }
}

TEST(ManhattanMetrics, GivesTheResidualAnglesModuloTheSymmetries) {
  const Eigen::Matrix3d R_gt = Rpy(-2.0, 15.0, 80.0);
  // The estimate's world frame: the truth's turned by 1.5 deg roll, 0.5 deg pitch, 2 deg yaw, then
  // relabelled by a symmetry (X -> Y, Y -> -X): the error sees only the small turn.
  const Eigen::Matrix3d turn = Rpy(1.5, 0.5, 2.0);
  const Eigen::Matrix3d relabel = CubeRotations()[7];
  const ManhattanError e = ManhattanFrameError(R_gt, R_gt * turn * relabel);
  EXPECT_NEAR(e.angle_deg, Eigen::AngleAxisd(turn).angle() / kRadPerDeg, 1e-9);
  EXPECT_NEAR(e.roll_deg, 1.5, 1e-9);
  EXPECT_NEAR(e.pitch_deg, 0.5, 1e-9);
  EXPECT_NEAR(e.yaw_mod90_deg, 2.0, 1e-9);
  // A 50 degree yaw is a 40 degree yaw the other way modulo the symmetries.
  EXPECT_NEAR(ManhattanFrameError(R_gt, R_gt * Rpy(0, 0, 50.0)).yaw_mod90_deg, 40.0, 1e-9);
}

}  // namespace
}  // namespace perceptbench
