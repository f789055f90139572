#include "datasets/core/camera.h"

#include <gtest/gtest.h>

namespace perceptbench {
namespace {

TEST(CameraTest, ProjectInvertsUnproject) {
  const CameraIntrinsics k;
  const Eigen::Vector3d p = k.Unproject(100.0, 400.0, 1.5);
  const Eigen::Vector2d uv = k.Project(p);
  EXPECT_NEAR(uv.x(), 100.0, 1e-9);
  EXPECT_NEAR(uv.y(), 400.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.Unproject(k.cx, k.cy, 2.0).x(), 0.0);
}

TEST(CameraTest, LookAtPointsZAtTargetAndYDown) {
  // Looking along world +x with world +z up: camera y = world -z, camera x = world -y.
  const Pose T = LookAt({0, 0, 0}, {1, 0, 0}, {0, 0, 1});
  EXPECT_TRUE(T.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(T.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(T.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace perceptbench
