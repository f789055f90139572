// VSD on a 6 x 1 depth fixture, computed by hand from the bop_toolkit formulas (pose_error.vsd with
// visibility.py in mode "bop19").
#include "experiments/evaluators/vsd.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::evaluators {
namespace {

// cx = cy = 0 so pixel (0, 0) has distance == depth exactly; the other pixels only enter the masks.
CameraIntrinsics FixtureCamera() {
  CameraIntrinsics K;
  K.width = 6;
  K.height = 1;
  K.fx = K.fy = 1000.0;
  K.cx = K.cy = 0.0;
  return K;
}

DepthImage Row(std::initializer_list<float> values) {
  DepthImage im(static_cast<int>(values.size()), 1, 1);
  im.data.assign(values.begin(), values.end());
  return im;
}

// pixel:  test   gt     est     visib_gt                    visib_est
// p0      1.0    1.0    1.125   yes (diff 0)                yes: 0.125 > delta, but visib_gt and est > 0
// p1      1.0    1.0    1.0     yes                         yes
// p2      0.5    1.0    1.0     no (occluded: 0.5 > delta)  no
// p3      0      1.0    0       yes (test depth missing)    no (no estimated surface)
// p4      1.0    0      1.0     no (no GT surface)          yes
// p5      0      0      0       no                          no
// union {p0, p1, p3, p4} = 4, intersection {p0, p1} = 2, |union| - |inter| = 2; distances on the
// intersection: p0 0.125 m, p1 0.
struct Fixture {
  DepthImage test = Row({1.0f, 1.0f, 0.5f, 0.0f, 1.0f, 0.0f});
  DepthImage gt = Row({1.0f, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f});
  DepthImage est = Row({1.125f, 1.0f, 1.0f, 0.0f, 1.0f, 0.0f});
};

TEST(VsdTest, StepCostByHand) {
  Fixture f;
  VsdParams params;
  params.taus = {0.05, 0.2};
  // Diameter 1 m: tau 0.05 -> p0 costs 1 (0.125 >= 0.05): e = (1 + 2) / 4 = 0.75.
  //               tau 0.2  -> p0 costs 0:                    e = (0 + 2) / 4 = 0.5.
  const Result<std::vector<double>> e = Vsd(f.test, f.est, f.gt, FixtureCamera(), 1.0, params);
  ASSERT_TRUE(e.ok()) << e.status().message();
  ASSERT_EQ(e->size(), 2u);
  EXPECT_DOUBLE_EQ((*e)[0], 0.75);
  EXPECT_DOUBLE_EQ((*e)[1], 0.5);
  // Diameter 0.625 m: p0's normalised distance is 0.125 / 0.625 = 0.2 and the step cost is ">= tau", so it
  // costs 1 at tau = 0.2 -> 0.75.
  params.taus = {0.2};
  EXPECT_DOUBLE_EQ((*Vsd(f.test, f.est, f.gt, FixtureCamera(), 0.625, params))[0], 0.75);
}

TEST(VsdTest, TruncatedLinearAndUnnormalisedCosts) {
  Fixture f;
  VsdParams params;
  params.taus = {0.2};
  params.cost = VsdCost::kTruncatedLinear;
  // p0: min(1, 0.125 / 0.2) = 0.625 -> e = (0.625 + 2) / 4 = 0.65625.
  EXPECT_DOUBLE_EQ((*Vsd(f.test, f.est, f.gt, FixtureCamera(), 1.0, params))[0], 0.65625);
  // Not normalised: tau in metres, the diameter is ignored (even 0).
  params.cost = VsdCost::kStep;
  params.normalized_by_diameter = false;
  params.taus = {0.1, 0.15};
  const Result<std::vector<double>> e = Vsd(f.test, f.est, f.gt, FixtureCamera(), 0.0, params);
  ASSERT_TRUE(e.ok()) << e.status().message();
  EXPECT_DOUBLE_EQ((*e)[0], 0.75);  // 0.125 >= 0.1
  EXPECT_DOUBLE_EQ((*e)[1], 0.5);   // 0.125 <  0.15
}

TEST(VsdTest, PerfectEstimateIsZeroAndEmptyUnionIsOne) {
  Fixture f;
  const Result<std::vector<double>> perfect = Vsd(f.test, f.gt, f.gt, FixtureCamera(), 1.0);
  ASSERT_TRUE(perfect.ok());
  ASSERT_EQ(perfect->size(), 10u);  // default taus: BOP19 np.arange(0.05, 0.51, 0.05)
  for (double e : *perfect) EXPECT_DOUBLE_EQ(e, 0.0);
  const DepthImage nothing = Row({0, 0, 0, 0, 0, 0});
  const Result<std::vector<double>> empty = Vsd(f.test, nothing, nothing, FixtureCamera(), 1.0);
  ASSERT_TRUE(empty.ok());
  for (double e : *empty) EXPECT_DOUBLE_EQ(e, 1.0);
}

TEST(VsdTest, RejectsBadInput) {
  Fixture f;
  EXPECT_FALSE(Vsd(f.test, f.est, Row({1, 1}), FixtureCamera(), 1.0).ok());
  EXPECT_FALSE(Vsd(DepthImage(), f.est, f.gt, FixtureCamera(), 1.0).ok());
  EXPECT_FALSE(Vsd(f.test, f.est, f.gt, FixtureCamera(), 0.0).ok());  // normalised needs a diameter
  VsdParams bad;
  bad.taus = {0.1, -1.0};
  const Result<std::vector<double>> e = Vsd(f.test, f.est, f.gt, FixtureCamera(), 1.0, bad);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("taus[1]"), std::string::npos);
  bad = VsdParams();
  bad.delta_m = -0.01;
  EXPECT_NE(bad.Validate().message().find("delta_m"), std::string::npos);
  DepthImage three_channel(6, 1, 3);
  EXPECT_FALSE(Vsd(three_channel, f.est, f.gt, FixtureCamera(), 1.0).ok());
}

TEST(VsdTest, DepthToDistance) {
  // fx = fy = 2, cx = cy = 0; pixel (u = 2, v = 1) at depth 2: X = 2 * 2 / 2 = 2, Y = 1 * 2 / 2 = 1,
  // distance sqrt(4 + 1 + 4) = 3.
  CameraIntrinsics K;
  K.fx = K.fy = 2.0;
  K.cx = K.cy = 0.0;
  DepthImage d(3, 2, 1, 0.0f);
  d.at(2, 1) = 2.0f;
  const Image<double> dist = DepthToDistance(d, K);
  EXPECT_DOUBLE_EQ(dist.at(2, 1), 3.0);
  EXPECT_DOUBLE_EQ(dist.at(0, 0), 0.0);
}

}  // namespace
}  // namespace perceptbench::evaluators
