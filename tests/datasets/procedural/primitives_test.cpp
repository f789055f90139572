#include "datasets/procedural/primitives.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/datasets/procedural/mesh_checks.h"

namespace perceptbench::procedural {
namespace {

using ::perceptbench::test_util::IsWatertight;
using ::perceptbench::test_util::SignedVolume;

TEST(PrimitivesTest, BoxIsClosedWithExactVolumeAndArea) {
  const Mesh box = MakeBox(0.1, 0.2, 0.3);
  ASSERT_TRUE(box.Validate().ok());
  EXPECT_TRUE(IsWatertight(box));
  EXPECT_NEAR(SignedVolume(box), 0.1 * 0.2 * 0.3, 1e-9);
  EXPECT_NEAR(box.SurfaceArea(), 2 * (0.02 + 0.03 + 0.06), 1e-7);
  EXPECT_NEAR(box.Diameter(), std::sqrt(0.01 + 0.04 + 0.09), 1e-6);
}

TEST(PrimitivesTest, IcosphereApproachesSphereVolume) {
  const Mesh s = MakeIcosphere(0.05, 4);
  ASSERT_TRUE(s.Validate().ok());
  EXPECT_EQ(s.triangles.size(), 20u * 256u);
  EXPECT_TRUE(IsWatertight(s));
  const double sphere = 4.0 / 3.0 * M_PI * std::pow(0.05, 3);
  EXPECT_NEAR(SignedVolume(s) / sphere, 1.0, 0.01);
  for (const auto& v : s.vertices) EXPECT_NEAR(v.norm(), 0.05, 1e-6);
}

TEST(PrimitivesTest, CylinderIsClosedAndOutwardFacing) {
  const Mesh c = MakeCylinder(0.04, 0.12, 128);
  ASSERT_TRUE(c.Validate().ok());
  EXPECT_TRUE(IsWatertight(c));
  EXPECT_NEAR(SignedVolume(c) / (M_PI * 0.04 * 0.04 * 0.12), 1.0, 0.005);
}

TEST(PrimitivesTest, PlaneHasUnitNormalAndArea) {
  const Mesh p = MakePlane(2.0, 3.0);
  ASSERT_TRUE(p.Validate().ok());
  EXPECT_NEAR(p.SurfaceArea(), 6.0, 1e-9);
  const auto& t = p.triangles[0];
  const Eigen::Vector3f n = (p.vertices[t[1]] - p.vertices[t[0]]).cross(p.vertices[t[2]] - p.vertices[t[0]]);
  EXPECT_GT(n.z(), 0);
}

}  // namespace
}  // namespace perceptbench::procedural
