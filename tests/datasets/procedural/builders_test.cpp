#include "datasets/procedural/builders.h"

#include <gtest/gtest.h>

#include <cmath>

#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"
#include "tests/datasets/procedural/mesh_checks.h"

namespace perceptbench::procedural {
namespace {

using test_util::IsWatertight;
using test_util::SignedVolume;

double PolygonArea(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector3i>& tris) {
  double a = 0;
  for (const auto& t : tris) {
    const Eigen::Vector2d u = p[t[1]] - p[t[0]], v = p[t[2]] - p[t[0]];
    a += 0.5 * (u.x() * v.y() - u.y() * v.x());
  }
  return a;
}

TEST(BuildersTest, EarClippingCoversNonConvexPolygonWithItsOrientation) {
  // L shape, counter-clockwise, area 3; then the same clockwise.
  std::vector<Eigen::Vector2d> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  auto tris = TriangulatePolygon(l);
  EXPECT_EQ(tris.size(), 4u);
  EXPECT_NEAR(PolygonArea(l, tris), 3.0, 1e-12);
  std::reverse(l.begin(), l.end());
  tris = TriangulatePolygon(l);
  EXPECT_NEAR(PolygonArea(l, tris), -3.0, 1e-12);
  for (const auto& t : tris) {  // every triangle keeps the clockwise orientation
    const Eigen::Vector2d u = l[t[1]] - l[t[0]], v = l[t[2]] - l[t[0]];
    EXPECT_LT(u.x() * v.y() - u.y() * v.x(), 0);
  }
}

TEST(BuildersTest, ExtrusionOfNonConvexPolygonIsClosedWithExactVolume) {
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}};  // clockwise
  const Mesh m = MakeExtrusion(l, -0.5, 1.5);
  ASSERT_TRUE(m.Validate().ok());
  EXPECT_TRUE(IsWatertight(m));
  EXPECT_NEAR(SignedVolume(m), 3.0 * 2.0, 1e-5);
  EXPECT_EQ(m.normals.size(), m.vertices.size());
}

TEST(BuildersTest, RevolutionOfRectangleIsAPolygonalCylinder) {
  const double r = 0.05, h = 0.2;
  const int n = 48;
  const Mesh m = MakeRevolution({{0, 0}, {r, 0}, {r, h}, {0, h}}, n);
  EXPECT_TRUE(IsWatertight(m));
  const double polygon_area = 0.5 * n * r * r * std::sin(2 * M_PI / n);
  EXPECT_NEAR(SignedVolume(m), polygon_area * h, 1e-9);
  // Sharp rims: the side's normals are radial, the caps' axial.
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3f& n3 = m.normals[i];
    EXPECT_NEAR(n3.norm(), 1.0, 1e-5);
    const bool axial = std::abs(std::abs(n3.z()) - 1) < 1e-5, radial = std::abs(n3.z()) < 1e-5;
    EXPECT_TRUE(axial || radial) << n3.transpose();
  }
}

TEST(BuildersTest, ThickenedContainerHasTheWallVolume) {
  // Straight open cylinder: outer radius R, height h, wall t: volume = pi R^2 h - pi (R-t)^2 (h-t).
  const double R = 0.04, h = 0.1, t = 0.005;
  const auto profile = ThickenContainerProfile({{0, 0}, {R, 0}, {R, h}}, t, kDefaultColor);
  ASSERT_EQ(profile.size(), 6u);
  EXPECT_DOUBLE_EQ(profile.back().r, 0.0);
  EXPECT_NEAR(profile.back().z, t, 1e-12);
  EXPECT_NEAR(profile[4].r, R - t, 1e-12);  // inner corner (mitred)
  EXPECT_NEAR(profile[4].z, t, 1e-12);
  const int n = 256;
  const Mesh m = MakeRevolution(profile, n);
  EXPECT_TRUE(IsWatertight(m));
  const double k = 0.5 * n * std::sin(2 * M_PI / n);  // polygon area / r^2
  EXPECT_NEAR(SignedVolume(m), k * (R * R * h - (R - t) * (R - t) * (h - t)), 1e-10);
}

TEST(BuildersTest, TorusLoopTubeAndCapsuleAreClosedWithAnalyticVolumes) {
  const double R = 0.1, r = 0.03;
  std::vector<ProfilePoint> loop;
  for (int i = 0; i < 64; ++i) loop.push_back({R + r * std::cos(2 * M_PI * i / 64), r * std::sin(2 * M_PI * i / 64)});
  const Mesh torus = MakeRevolutionLoop(loop, 128);
  EXPECT_TRUE(IsWatertight(torus));
  EXPECT_NEAR(SignedVolume(torus) / (2 * M_PI * M_PI * R * r * r), 1.0, 0.01);

  const Mesh tube = MakeTube({{0, 0, 0}, {0.1, 0, 0}, {0.2, 0.05, 0.02}, {0.3, 0.05, 0.1}}, 0.01, 32);
  EXPECT_TRUE(IsWatertight(tube));
  EXPECT_GT(SignedVolume(tube), 0);

  const Eigen::Vector3d p0(0.1, 0.2, 0.3), p1(0.3, 0.1, 0.5);
  const double cr = 0.02, len = (p1 - p0).norm();
  const Mesh capsule = MakeCapsule(p0, p1, cr, 64);
  EXPECT_TRUE(IsWatertight(capsule));
  EXPECT_NEAR(SignedVolume(capsule) / (M_PI * cr * cr * len + 4.0 / 3.0 * M_PI * cr * cr * cr), 1.0, 0.02);
  const MassProperties mp = ComputeMassProperties(capsule);
  EXPECT_LT((mp.center_of_mass - (p0 + p1) / 2).norm(), 1e-5);
}

TEST(BuildersTest, LoftWithPoleAndCapsIsClosed) {
  // A square pyramid: ring then apex pole; and a frustum with both caps.
  std::vector<Eigen::Vector3d> sq = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  std::vector<Eigen::Vector3d> small = {{-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}};
  const Mesh pyramid = MakeLoft({sq, {{0, 0, 3}}}, {kDefaultColor, kDefaultColor});
  EXPECT_TRUE(IsWatertight(pyramid));
  EXPECT_NEAR(SignedVolume(pyramid), 4.0 * 3.0 / 3.0, 1e-5);
  const Mesh frustum = MakeLoft({sq, small}, {kDefaultColor, kDefaultColor});
  EXPECT_TRUE(IsWatertight(frustum));
  EXPECT_NEAR(SignedVolume(frustum), (4.0 + 1.0 + 2.0) / 3.0, 1e-5);
}

TEST(MeshOpsTest, MassPropertiesOfAnOffsetBoxAreAnalytic) {
  const double a = 0.1, b = 0.2, c = 0.4;
  Mesh box = MakeBox(a, b, c);
  const Eigen::Vector3d offset(1.0, -2.0, 0.5);
  TransformMesh(box, Eigen::Affine3d(Eigen::Translation3d(offset)));
  const MassProperties mp = ComputeMassProperties(box);
  const double v = a * b * c;
  // Vertices are floats: the box corners far from the origin carry ~1e-7 relative rounding.
  EXPECT_NEAR(mp.volume_m3 / v, 1.0, 1e-5);
  EXPECT_LT((mp.center_of_mass - offset).norm(), 1e-6);
  EXPECT_NEAR(mp.inertia(0, 0) / (v * (b * b + c * c) / 12), 1.0, 1e-4);
  EXPECT_NEAR(mp.inertia(1, 1) / (v * (a * a + c * c) / 12), 1.0, 1e-4);
  EXPECT_NEAR(mp.inertia(2, 2) / (v * (a * a + b * b) / 12), 1.0, 1e-4);
  EXPECT_NEAR(mp.inertia(0, 1), 0.0, 1e-10);
}

TEST(MeshOpsTest, ReflectionKeepsTheMeshFacingOutward) {
  Mesh m = MakeRevolution({{0, 0}, {0.05, 0}, {0.02, 0.1}, {0, 0.1}}, 32);
  const double before = SignedVolume(m);
  Eigen::Affine3d mirror = Eigen::Affine3d::Identity();
  mirror.linear().diagonal() << -1, 1, 1;
  TransformMesh(m, mirror);
  EXPECT_NEAR(SignedVolume(m), before, 1e-9);
  EXPECT_TRUE(IsClosedManifold(m));
}

TEST(MeshOpsTest, ClosedManifoldCheckAgreesWithIndependentCheck) {
  EXPECT_TRUE(IsClosedManifold(MakeBox(1, 2, 3)));
  EXPECT_TRUE(IsClosedManifold(MakeIcosphere(1, 2)));
  EXPECT_FALSE(IsClosedManifold(MakePlane(1, 1)));
  Mesh flipped_face = MakeBox(1, 1, 1);
  std::swap(flipped_face.triangles[0][1], flipped_face.triangles[0][2]);
  EXPECT_FALSE(IsClosedManifold(flipped_face));
  EXPECT_FALSE(IsWatertight(flipped_face));
}

TEST(MeshOpsTest, CreaseNormalsKeepSmoothSurfacesShared) {
  Mesh sphere = MakeIcosphere(1.0, 2);
  const size_t n = sphere.vertices.size();
  ComputeCreaseNormals(sphere, 35);
  EXPECT_EQ(sphere.vertices.size(), n);
  for (size_t i = 0; i < n; ++i) EXPECT_GT(sphere.normals[i].dot(sphere.vertices[i].normalized()), 0.99);
  Mesh box = MakeBox(1, 1, 1);
  ComputeCreaseNormals(box, 35);
  EXPECT_EQ(box.vertices.size(), 24u);
  EXPECT_TRUE(IsWatertight(box));
}

}  // namespace
}  // namespace perceptbench::procedural
