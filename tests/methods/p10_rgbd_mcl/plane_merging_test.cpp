#include "methods/p10_rgbd_mcl/plane_merging.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace perceptbench::p10 {
namespace {

// A noisy view of the wall x = x0 over y in [y0, y1], z in [0, 2.5]: 1 cm Gaussian noise on x, the
// plane fitted to the points.
PlanarPolygon WallView(double x0, double y0, double y1, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector3d> pts;
  const int ny = int(std::lround((y1 - y0) / 0.05)), nz = int(std::lround(2.5 / 0.05));
  for (int i = 0; i <= ny; ++i) {
    for (int j = 0; j <= nz; ++j) pts.emplace_back(x0 + noise(rng), y0 + 0.05 * i, 0.05 * j);
  }
  Eigen::Vector3d n, c;
  double d = 0.0;
  FitPlane(pts, {}, &n, &d, &c);
  if (n.x() < 0) n = -n, d = -d;
  return PolygonOnPlane(pts, n, d, 400);
}

TEST(P10PlaneMerging, MergesTwoViewsOfAWallAndKeepsWalls10cmApart) {
  const PlanarPolygon a = WallView(2.0, 0.0, 4.0, 1), b = WallView(2.0, 0.3, 3.8, 2);
  const std::vector<PlanarPolygon> merged = MergePlanes({a, b}, Eigen::Vector3d(1, 2, 1), PlaneMergingParams());
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(merged[0].normal.x(), 1.0, 1e-3);
  EXPECT_NEAR(merged[0].offset, 2.0, 0.01);
  EXPECT_EQ(merged[0].point_count, a.point_count + b.point_count);
  EXPECT_NEAR(merged[0].area_m2, 4.0 * 2.5, 0.2);
  const PlanarPolygon c = WallView(2.1, 0.0, 4.0, 3);
  const std::vector<PlanarPolygon> two = MergePlanes({a, c}, Eigen::Vector3d(1, 2, 1), PlaneMergingParams());
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(std::abs(two[0].offset - two[1].offset), 0.1, 0.02);
}

TEST(P10PlaneMerging, OverlapBelowTheThresholdOrOutsideTheRadiusIsNotMerged) {
  const PlanarPolygon a = WallView(2.0, 0.0, 2.0, 1), b = WallView(2.0, 1.0, 4.0, 2);  // b: 1/3 inside a
  EXPECT_NEAR(OverlapFraction(b, a), 1.0 / 3.0, 0.05);
  EXPECT_EQ(MergePlanes({a, b}, Eigen::Vector3d(1, 2, 1), PlaneMergingParams()).size(), 2u);
  EXPECT_EQ(MergePlanes({a, b}, Eigen::Vector3d(20, 2, 1), PlaneMergingParams()).size(), 0u) << "centroids > 5 m away";
}

}  // namespace
}  // namespace perceptbench::p10
