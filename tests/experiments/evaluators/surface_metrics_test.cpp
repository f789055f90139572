// Ground-truth surface metrics of the p14 family on meshes with known answers: a plane against itself,
// against a shifted copy, against a smaller patch, a sphere, degenerate triangles, triangle quality.
#include "experiments/evaluators/surface_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "datasets/procedural/primitives.h"

namespace perceptbench::evaluators {
namespace {

using Eigen::Vector3d;

Mesh Shifted(Mesh m, const Eigen::Vector3f& t) {
  for (auto& v : m.vertices) v += t;
  return m;
}

// A 0.2 m x 0.2 m plane split into a 20 x 20 grid of squares (800 triangles), z = 0.
Mesh GridPlane(double side = 0.2, int n = 20) {
  Mesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) m.vertices.emplace_back(float(side * (double(i) / n - 0.5)), float(side * (double(j) / n - 0.5)), 0.f);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.triangles.emplace_back(a, a + 1, a + n + 2);
      m.triangles.emplace_back(a, a + n + 2, a + n + 1);
    }
  }
  return m;
}

std::vector<Vector3d> GridPoints(double side, int n, double z) {
  std::vector<Vector3d> pts;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) pts.emplace_back(side * ((i + 0.5) / n - 0.5), side * ((j + 0.5) / n - 0.5), z);
  }
  return pts;
}

TEST(PointTriangleDistanceTest, RegionsAndDegenerateTriangles) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(PointTriangleDistance({0.2, 0.2, 0.5}, a, b, c), 0.5, 1e-12);   // above the face
  EXPECT_NEAR(PointTriangleDistance({-1, -1, 0}, a, b, c), std::sqrt(2.0), 1e-12);  // vertex region
  EXPECT_NEAR(PointTriangleDistance({0.5, -2, 0}, a, b, c), 2.0, 1e-12);      // edge region
  EXPECT_NEAR(PointTriangleDistance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-12);  // hypotenuse
  EXPECT_NEAR(PointTriangleDistance({0.5, 1, 0}, a, b, b), 1.0, 1e-12);       // segment
  EXPECT_NEAR(PointTriangleDistance({0, 0, 3}, a, a, a), 3.0, 1e-12);         // point
}

TEST(TriangleMeshDistanceTest, MatchesBruteForceOnASphere) {
  const Mesh sphere = procedural::MakeIcosphere(0.05, 3);
  const TriangleMeshDistance d(sphere);
  EXPECT_EQ(d.size(), sphere.triangles.size());
  for (int i = 0; i < 60; ++i) {
    const double t = i * 0.37;
    const Vector3d p(0.11 * std::cos(t) * std::sin(1.3 * t), 0.09 * std::sin(t), 0.12 * std::cos(0.7 * t));
    double brute = 1e9;
    for (const auto& tri : sphere.triangles) {
      brute = std::min(brute, PointTriangleDistance(p, sphere.vertices[tri[0]].cast<double>(),
                                                    sphere.vertices[tri[1]].cast<double>(),
                                                    sphere.vertices[tri[2]].cast<double>()));
    }
    EXPECT_NEAR(d.Distance(p), brute, 1e-12) << i;
  }
  // Far outside the grid still exact: about |p| - radius (up to the facet error of level 3).
  EXPECT_NEAR(d.Distance({1.0, 0, 0}), 0.95, 1e-3);
  EXPECT_TRUE(std::isinf(TriangleMeshDistance(Mesh()).Distance({0, 0, 0})));
}

TEST(ScoreSurfaceTest, PlaneAgainstItselfIsZero) {
  const Mesh plane = GridPlane();
  const auto visible = GridPoints(0.2, 50, 0.0);
  auto s = ScoreSurface(plane, plane, visible);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_NEAR(s->accuracy_mean_m, 0.0, 1e-9);
  EXPECT_NEAR(s->completeness_mean_m, 0.0, 1e-9);
  EXPECT_NEAR(s->chamfer_m, 0.0, 1e-9);
  EXPECT_NEAR(s->hausdorff_m, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(s->coverage, 1.0);
  EXPECT_EQ(s->visible_triangles, plane.triangles.size());
  EXPECT_EQ(s->quality.triangles, 800u);
}

TEST(ScoreSurfaceTest, ShiftedPlaneScoresTheShift) {
  const Mesh truth = GridPlane();
  const auto visible = GridPoints(0.2, 50, 0.0);
  for (double shift : {0.001, 0.003, 0.01}) {
    const Mesh recon = Shifted(truth, Eigen::Vector3f(0, 0, float(shift)));
    auto s = ScoreSurface(recon, truth, visible);
    ASSERT_TRUE(s.ok()) << s.status().message();
    EXPECT_NEAR(s->accuracy_mean_m, shift, 1e-6) << shift;
    EXPECT_NEAR(s->accuracy_max_m, shift, 1e-6) << shift;
    EXPECT_NEAR(s->completeness_mean_m, shift, 1e-6) << shift;
    EXPECT_NEAR(s->chamfer_m, shift, 1e-6) << shift;
    EXPECT_NEAR(s->hausdorff_m, shift, 1e-6) << shift;
    // Coverage tolerance 5 mm: covered up to a 3 mm shift, not at 10 mm.
    EXPECT_DOUBLE_EQ(s->coverage, shift < 0.005 ? 1.0 : 0.0) << shift;
  }
}

TEST(ScoreSurfaceTest, HalfPatchCoversHalfTheVisibleSurface) {
  const Mesh truth = GridPlane(0.2, 20);
  const auto visible = GridPoints(0.2, 40, 0.0);
  // Reconstruction: the x < 0 half of the truth's triangles only.
  Mesh half = truth;
  half.triangles.clear();
  for (const auto& t : truth.triangles) {
    if (truth.vertices[t[0]].x() <= 1e-6 && truth.vertices[t[1]].x() <= 1e-6 && truth.vertices[t[2]].x() <= 1e-6) {
      half.triangles.push_back(t);
    }
  }
  SurfaceScoreOptions o;
  o.coverage_tolerance_m = 0.001;
  auto s = ScoreSurface(half, truth, visible, o);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_NEAR(s->accuracy_mean_m, 0.0, 1e-9);       // what is there lies on the truth
  EXPECT_NEAR(s->coverage, 0.5, 0.03);              // half the points, plus a 1 mm band
  EXPECT_NEAR(s->completeness_max_m, 0.1 - 0.0025, 1e-6);  // the farthest visible point (x = 97.5 mm)
  EXPECT_GT(s->completeness_mean_m, 0.02);
}

TEST(ScoreSurfaceTest, OnlyTheVisiblePartOfTheTruthCounts) {
  // The truth is two planes 5 cm apart; the sensor saw only the z = 0 one. A reconstruction of the z = 0
  // plane is perfect: it is not penalised for the unseen plane.
  Mesh truth = GridPlane();
  truth.Append(Shifted(GridPlane(), {0, 0, 0.05f}));
  auto s = ScoreSurface(GridPlane(), truth, GridPoints(0.2, 60, 0.0));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->visible_triangles, 800u);
  EXPECT_NEAR(s->chamfer_m, 0.0, 1e-9);
}

TEST(ScoreSurfaceTest, VertexOnlyReconstructionUsesItsVertices) {
  Mesh graph;
  for (const auto& p : GridPoints(0.2, 20, 0.002)) graph.vertices.push_back(p.cast<float>());
  auto s = ScoreSurface(graph, GridPlane(), GridPoints(0.2, 20, 0.0));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_NEAR(s->accuracy_mean_m, 0.002, 1e-6);
  EXPECT_NEAR(s->completeness_mean_m, 0.002, 1e-6);
  EXPECT_EQ(s->quality.triangles, 0u);
}

TEST(ScoreSurfaceTest, BadInputIsAnError) {
  const Mesh plane = GridPlane();
  EXPECT_FALSE(ScoreSurface(Mesh(), plane, GridPoints(0.2, 5, 0)).ok());
  EXPECT_FALSE(ScoreSurface(plane, plane, {}).ok());
  EXPECT_FALSE(ScoreSurface(plane, plane, {Vector3d(NAN, 0, 0)}).ok());
  EXPECT_FALSE(ScoreSurface(plane, plane, GridPoints(0.2, 5, 1.0)).ok());  // nothing visible: wrong frame
  SurfaceScoreOptions bad;
  bad.coverage_tolerance_m = 0;
  EXPECT_FALSE(ScoreSurface(plane, plane, GridPoints(0.2, 5, 0), bad).ok());
}

TEST(SampleMeshSurfaceTest, SpacingBoundsTheSampleDistance) {
  const Mesh plane = GridPlane();  // 10 mm squares
  const auto samples = SampleMeshSurface(plane, 0.002);
  // Every point of the plane is within ~ one spacing of a sample: check a dense probe set.
  Mesh cloud;
  for (const auto& s : samples) cloud.vertices.push_back(s.cast<float>());
  for (size_t i = 0; i < cloud.vertices.size(); ++i) cloud.triangles.emplace_back(int(i), int(i), int(i));
  const TriangleMeshDistance to_samples(cloud);
  double worst = 0;
  for (const auto& p : GridPoints(0.19, 37, 0.0)) worst = std::max(worst, to_samples.Distance(p));
  EXPECT_LT(worst, 0.002);
  for (const auto& s : samples) EXPECT_NEAR(s.z(), 0.0, 1e-9);
}

TEST(TriangleQualityTest, EquilateralIsOneAndSlivers) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5f, float(std::sqrt(3.0) / 2), 0}, {2, 0, 0}, {3, 0, 0}, {2.5f, 0.01f, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  const TriangleQuality q = ComputeTriangleQuality(m);
  EXPECT_EQ(q.triangles, 2u);
  EXPECT_NEAR(q.mean_radius_ratio, (1.0 + 0.0008) / 2, 0.01);
  EXPECT_NEAR(q.fraction_skinny, 0.5, 1e-12);
  EXPECT_GT(q.mean_min_angle_deg, 29.0);
  EXPECT_LT(q.mean_min_angle_deg, 31.0);
}

}  // namespace
}  // namespace perceptbench::evaluators
