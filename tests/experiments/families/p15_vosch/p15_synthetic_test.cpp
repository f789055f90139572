// The p15 synthetic objects: points on the analytic surfaces, deterministic, uniform rotations.
#include "experiments/families/p15_vosch/p15_synthetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::experiments::p15 {
namespace {

TEST(P15Synthetic, SevenShapesSevenColours) {
  EXPECT_EQ(SyntheticShapes().size(), 7u);
  EXPECT_EQ(SyntheticColours().size(), 7u);
}

TEST(P15Synthetic, PointsLieOnTheAnalyticSurfaces) {
  auto sphere = SampleShapeSurface("sphere", 2000, 7);
  ASSERT_TRUE(sphere.ok());
  for (const auto& p : *sphere) EXPECT_NEAR(p.norm(), 0.05, 1e-6);
  auto torus = SampleShapeSurface("torus", 2000, 7);
  ASSERT_TRUE(torus.ok());
  for (const auto& p : *torus) {
    const double rho = std::hypot(p.x(), p.y());
    EXPECT_NEAR(std::hypot(rho - 0.06, p.z()), 0.02, 1e-6);
  }
  auto cube = SampleShapeSurface("cube", 2000, 7);
  ASSERT_TRUE(cube.ok());
  for (const auto& p : *cube) EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 0.04, 1e-6);
  // The die: same 8 cm bounds as the cube, but rounded: no point near a sharp corner.
  auto die = SampleShapeSurface("die", 5000, 7);
  ASSERT_TRUE(die.ok());
  for (const auto& p : *die) {
    EXPECT_LE(p.cwiseAbs().maxCoeff(), 0.04 + 1e-6);
    EXPECT_GT((p.cwiseAbs() - Eigen::Vector3f::Constant(0.04f)).norm(), 0.003);
  }
  auto plane = SampleShapeSurface("plane", 500, 7);
  ASSERT_TRUE(plane.ok());
  for (const auto& p : *plane) EXPECT_EQ(p.z(), 0.0f);
}

TEST(P15Synthetic, SamplingIsDeterministicAndSeeded) {
  auto a = SampleShapeSurface("cone", 100, 1), b = SampleShapeSurface("cone", 100, 1), c = SampleShapeSurface("cone", 100, 2);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ((*a)[17], (*b)[17]);
  EXPECT_NE((*a)[17], (*c)[17]);
}

TEST(P15Synthetic, BadInputIsAnError) {
  auto bad = SampleShapeSurface("teapot", 10, 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("cylinder"), std::string::npos);  // lists the valid names
  EXPECT_FALSE(SampleShapeSurface("cube", 0, 1).ok());
}

TEST(P15Synthetic, UniformRotationIsARotation) {
  for (uint64_t s = 0; s < 20; ++s) {
    const Eigen::Matrix3f r = UniformRotation(s);
    EXPECT_NEAR((r * r.transpose() - Eigen::Matrix3f::Identity()).norm(), 0.0, 1e-5);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-5);
  }
  EXPECT_FALSE(UniformRotation(1).isApprox(UniformRotation(2)));
}

TEST(P15Synthetic, ColouredCloudMovesAlongZAndColoursEveryPoint) {
  const std::vector<Eigen::Vector3f> points = {{0.1f, -0.2f, 0.0f}, {0.0f, 0.0f, -0.05f}};
  const auto cloud = ColouredCloud(points, {{220, 40, 40}}, 1.0f);
  ASSERT_EQ(cloud->size(), 2u);
  EXPECT_EQ(cloud->width, 2u);
  EXPECT_EQ(cloud->height, 1u);
  EXPECT_TRUE(cloud->is_dense);
  EXPECT_EQ((*cloud)[0].x, 0.1f);
  EXPECT_EQ((*cloud)[0].y, -0.2f);
  EXPECT_EQ((*cloud)[0].z, 1.0f);
  EXPECT_EQ((*cloud)[1].z, -0.05f + 1.0f);
  for (const auto& p : cloud->points) EXPECT_EQ(int(p.r) * 1000000 + int(p.g) * 1000 + int(p.b), 220040040);
}

}  // namespace
}  // namespace perceptbench::experiments::p15
