// methods/p07_odufinder/over_segmentation.h: the corrected Eq. (1) at its anchors (r^2 = 400 px^2 at
// x = A, ~600 for few keypoints, ~200 for many), the unit switch and the fixed radius; region growing
// on hand-made points under both rules; bad params name their key.
#include "methods/p07_odufinder/over_segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace perceptbench::p07 {
namespace {

TEST(OverSegmentationTest, CorrectedEq1Gives400AtA) {
  const OverSegmentationParams p;  // A = 800, K = 0.02, r2 in [200, 600]
  EXPECT_NEAR(Eq1Value(800, p), 400.0, 1e-9);  // the mean of the extremes at x = A
  for (double x : {0.0, 200.0, 400.0}) EXPECT_NEAR(Eq1Value(x, p), 600.0, 0.2) << x;  // ~600 at x <= 400
  EXPECT_NEAR(Eq1Value(700, p), 552.4, 0.1);
  EXPECT_NEAR(Eq1Value(900, p), 247.6, 0.1);
  EXPECT_NEAR(Eq1Value(1200, p), 200.0, 0.2);
  EXPECT_GT(Eq1Value(799, p), Eq1Value(801, p)) << "more keypoints, smaller radius";
  EXPECT_NEAR(GrowingRadiusPx(800, p), 20.0, 1e-9);  // squared units: r = sqrt(400)
  EXPECT_NEAR(GrowingRadiusPx(0, p), std::sqrt(600.0), 0.01);
  OverSegmentationParams linear = p;
  linear.units = RadiusUnits::kLinear;
  EXPECT_NEAR(GrowingRadiusPx(800, linear), 400.0, 1e-9);  // the misreading: radii of 200-600 px
  OverSegmentationParams fixed = p;
  fixed.fixed_radius_px = 14.0;
  EXPECT_EQ(GrowingRadiusPx(100, fixed), 14.0);
  EXPECT_EQ(GrowingRadiusPx(5000, fixed), 14.0);
}

// A 5 x 5 grid with 5 px spacing (a textured patch), a chain of 6 points 10 px apart (an edge) and
// an isolated point, at r = 12 px.
std::vector<PointUv> HandMadePoints() {
  std::vector<PointUv> points;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) points.push_back({100.f + 5.f * i, 100.f + 5.f * j});
  }
  for (int k = 0; k < 6; ++k) points.push_back({300.f + 10.f * k, 100.f});
  points.push_back({500.f, 400.f});
  return points;
}

TEST(OverSegmentationTest, RegionGrowingOnHandMadePoints) {
  const std::vector<PointUv> points = HandMadePoints();
  // Connected components: the grid, the chain (each link 10 px <= 12 px) and the isolated point.
  const std::vector<int> comp = GrowRegions(points, 12.0, CoreRule::kComponents, 3);
  ASSERT_EQ(comp.size(), points.size());
  for (int i = 0; i < 25; ++i) EXPECT_EQ(comp[i], 0) << i;
  for (int k = 25; k < 31; ++k) EXPECT_EQ(comp[k], 1) << k;
  EXPECT_EQ(comp[31], 2);
  // Reference rule: the seed (a grid corner, 7 neighbours) grows and the grid's core follows; two
  // border points, (100, 115) and (100, 120), are popped after their neighbours were taken (at most 3
  // unassigned left) and stay clusters of one. A chain point has at most 2 neighbours, so the chain
  // does not grow: six clusters of one (Python replay of the reference loop: the same numbering).
  const std::vector<int> core = GrowRegions(points, 12.0, CoreRule::kReference, 3);
  const std::vector<int> expected{0, 0, 0, 1, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                                  0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_EQ(core, expected);
  // Without the core rule's limit (0 unassigned needed) the chain is one cluster again.
  const std::vector<int> loose = GrowRegions(points, 12.0, CoreRule::kReference, 0);
  EXPECT_EQ(loose[25], loose[30]);
  // A smaller radius (4 px) splits the grid into singletons under either rule.
  const std::vector<int> tight = GrowRegions(points, 4.0, CoreRule::kComponents, 3);
  EXPECT_EQ(std::set<int>(tight.begin(), tight.end()).size(), points.size());
  EXPECT_TRUE(GrowRegions({}, 12.0, CoreRule::kReference, 3).empty());
}

TEST(OverSegmentationTest, BadParamsNameTheirKey) {
  const auto error_of = [](auto edit) {
    OverSegmentationParams p;
    edit(p);
    const Status s = p.Validate();
    return s.ok() ? std::string("(ok)") : s.message();
  };
  EXPECT_NE(error_of([](auto& p) { p.r2_min = 700; }).find("r2_min"), std::string::npos);
  EXPECT_NE(error_of([](auto& p) { p.k_slope = 0; }).find("k_slope"), std::string::npos);
  EXPECT_NE(error_of([](auto& p) { p.fixed_radius_px = -1; }).find("fixed_radius_px"), std::string::npos);
  EXPECT_EQ(error_of([](auto&) {}), "(ok)");
}

}  // namespace
}  // namespace perceptbench::p07
