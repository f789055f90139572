#include "methods/p05_manhattan/manhattan_msac.h"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "datasets/core/rng.h"
#include "experiments/evaluators/manhattan_metrics.h"
#include "tests/support/test_support.h"

namespace perceptbench::p05 {
namespace {

constexpr double kRad = test_support::kPi / 180.0;

Eigen::Matrix3d YawPitchRoll(double yaw_deg, double pitch_deg, double roll_deg) {
  return (Eigen::AngleAxisd(yaw_deg * kRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_deg * kRad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(P05ManhattanMsac, HypothesisIsOrthonormal) {
  Rng rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  int made = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d a = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d B1(g(rng), g(rng), 3.0 + g(rng)), B2(g(rng), g(rng), 3.0 + g(rng));
    const auto axes = HypothesisFromPixels(a, B1, B2, 0.01);
    if (!axes) continue;
    ++made;
    EXPECT_TRUE((axes->transpose() * *axes).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(axes->determinant(), 1.0, 1e-12);
    EXPECT_TRUE(axes->col(0).isApprox(a, 1e-12)) << "N1 = a";
    // N2 is B2 - B1 without its component along a.
    const Eigen::Vector3d d = B2 - B1;
    EXPECT_TRUE(axes->col(1).isApprox((d - a * a.dot(d)).normalized(), 1e-12));
  }
  EXPECT_GT(made, 190);
  // Degenerate draws: B1 = B2, and B2 - B1 along a.
  const Eigen::Vector3d a = Eigen::Vector3d::UnitZ();
  EXPECT_FALSE(HypothesisFromPixels(a, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3), 0.01));
  EXPECT_FALSE(HypothesisFromPixels(a, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1.001, 2, 4), 0.01));
  EXPECT_TRUE(HypothesisFromPixels(a, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1.05, 2, 4), 0.01));
}

// A on the floor (normal = world Z), B1 and B2 on the wall x = 2 (normal = world X): the hypothesis
// is the room frame up to its symmetries, and StableAxes names it exactly as the truth.
TEST(P05ManhattanMsac, ThreeExactPixelsRecoverKnownFrame) {
  const Eigen::Matrix3d R = YawPitchRoll(25.0, -18.0, 4.0);  // R_cam_world
  const Eigen::Vector3d t(0.3, -1.1, 0.2);                    // world origin in the camera
  auto to_cam = [&](const Eigen::Vector3d& world) -> Eigen::Vector3d { return R * world + t; };
  const Eigen::Vector3d a = R.col(2);
  const Eigen::Vector3d B1 = to_cam(Eigen::Vector3d(2.0, 0.4, 1.3)), B2 = to_cam(Eigen::Vector3d(2.0, -0.9, 0.5));
  const auto axes = HypothesisFromPixels(a, B1, B2, 0.01);
  ASSERT_TRUE(axes);
  EXPECT_NEAR(ManhattanFrameError(R, *axes).angle_deg, 0.0, 1e-6);
  ManhattanPrior prior;
  prior.up_camera = R.col(2) + Eigen::Vector3d(0.1, -0.05, 0.2);  // roughly up
  prior.previous_R_cam_world = R * YawPitchRoll(30.0, 0.0, 0.0);  // yaw 30 degrees off
  EXPECT_TRUE(StableAxes(*axes, prior).isApprox(R, 1e-9));
  prior.previous_R_cam_world = R * YawPitchRoll(60.0, 0.0, 0.0);  // nearer the next quarter turn
  EXPECT_TRUE(StableAxes(*axes, prior).isApprox(R * YawPitchRoll(90.0, 0.0, 0.0), 1e-9));
}

// Normals at known angles to the identity frame's X axis (turned about Z): errors 0, 2, 4, 10, 30
// degrees with T = 5 and multiplier 10.
TEST(P05ManhattanMsac, ScorersGiveHandComputedCosts) {
  ScoringSet set;
  for (double deg : {0.0, 2.0, 4.0, 10.0, 30.0}) {
    set.nx.push_back(float(std::cos(deg * kRad)));
    set.ny.push_back(float(std::sin(deg * kRad)));
    set.nz.push_back(0.0f);
    set.points.emplace_back(0.0f, 0.0f, 1.0f);
    set.pixel.push_back(uint32_t(set.pixel.size()));
  }
  EXPECT_NEAR(AxisErrorRad(Eigen::Vector3d(std::cos(30 * kRad), std::sin(30 * kRad), 0), Eigen::Matrix3d::Identity()),
              30 * kRad, 1e-12);
  EXPECT_NEAR(AxisErrorRad(Eigen::Vector3d(std::cos(70 * kRad), std::sin(70 * kRad), 0), Eigen::Matrix3d::Identity()),
              20 * kRad, 1e-12) << "70 degrees from X is 20 from Y";
  const ScoringParams params{5.0, 10.0};
  const HypothesisScore s = ScoreHypothesis(set, Eigen::Matrix3d::Identity(), params);
  EXPECT_EQ(s.inliers, 3);
  EXPECT_NEAR(s.inlier_error_deg, 6.0, 2e-3);  // float normals
  EXPECT_DOUBLE_EQ(s.Cost(Scorer::kRansac, set.size(), params), -3.0);
  EXPECT_NEAR(s.Cost(Scorer::kMsac, set.size(), params), 6.0 + 2 * 5.0, 2e-3);
  EXPECT_NEAR(s.Cost(Scorer::kVariant, set.size(), params), 6.0 + 2 * 50.0, 2e-3);
  // The same pixels 40 degrees further round: 40, 42, 44, 50, 70 -> errors 40, 42, 44, 40, 20: no inliers.
  const HypothesisScore none = ScoreHypothesis(set, YawPitchRoll(40.0, 0, 0), params);
  EXPECT_EQ(none.inliers, 0);
  EXPECT_NEAR(none.Cost(Scorer::kVariant, set.size(), params), 5 * 50.0, 1e-9);
}

// One labelled synthetic view: the room's floor (30 % of the pixels) and two walls (40 %) with 2-degree
// normal noise (far surfaces), a box turned 30 degrees about Z on the floor (its two side faces,
// 30 %) with exact normals (near). The box frame shares Z with the room. MSAC's capped cost prefers
// the tight box frame; the variant's 10 T outlier cost and RANSAC's count prefer the larger room.
ScoringSet RoomAndBox(const Eigen::Matrix3d& R_room, const Eigen::Matrix3d& R_box) {
  Rng rng(11);
  std::normal_distribution<double> noise(0.0, 2.0 * kRad);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  ScoringSet set;
  auto add = [&](const Eigen::Matrix3d& R, int axis, double offset, bool noisy) {
    Eigen::Vector3d w(coord(rng), coord(rng), coord(rng));
    w[axis] = offset;  // on the plane axis = offset of frame R
    const Eigen::Vector3d p = R * w + Eigen::Vector3d(0, 0, 4.0);
    Eigen::Vector3d n = R.col(axis);
    if (noisy) n = (n + noise(rng) * R.col((axis + 1) % 3) + noise(rng) * R.col((axis + 2) % 3)).normalized();
    set.nx.push_back(float(n.x()));
    set.ny.push_back(float(n.y()));
    set.nz.push_back(float(n.z()));
    set.points.push_back(p.cast<float>());
    set.pixel.push_back(uint32_t(set.pixel.size()));
  };
  for (int i = 0; i < 10000; ++i) {
    const int bucket = i % 10;
    if (bucket < 3) add(R_room, 2, -1.2, true);       // floor
    else if (bucket < 5) add(R_room, 0, 2.5, true);   // wall x
    else if (bucket < 7) add(R_room, 1, 3.0, true);   // wall y
    else if (bucket < 9) add(R_box, 0, 0.4, false);   // box side x
    else add(R_box, 1, 0.3, false);                   // box side y
  }
  return set;
}

TEST(P05ManhattanMsac, VariantPicksRoomOverBoxCovering30Percent) {
  const Eigen::Matrix3d R_room = YawPitchRoll(10.0, -15.0, 2.0);
  const Eigen::Matrix3d R_box = R_room * YawPitchRoll(30.0, 0.0, 0.0);
  const ScoringSet set = RoomAndBox(R_room, R_box);
  const std::vector<Scorer> scorers = {Scorer::kRansac, Scorer::kMsac, Scorer::kVariant};
  const auto best = BestAtBudgets(set, {64, 512}, scorers, ScoringParams{5.0, 10.0}, 0.01, 5);
  ASSERT_EQ(best.size(), 3u);
  for (const auto& per_scorer : best) {
    ASSERT_EQ(per_scorer.size(), 2u);
    EXPECT_EQ(per_scorer[0].budget, 64);
    EXPECT_EQ(per_scorer[1].budget, 512);
    ASSERT_TRUE(per_scorer[1].found);
  }
  EXPECT_LT(ManhattanFrameError(R_room, best[2][1].axes).angle_deg, 2.0) << "variant: the room";
  EXPECT_LT(ManhattanFrameError(R_room, best[0][1].axes).angle_deg, 2.0) << "ransac: the room";
  EXPECT_LT(ManhattanFrameError(R_box, best[1][1].axes).angle_deg, 2.0) << "msac: the tight box";
  // A larger budget never scores worse (the first 64 draws are the first 64 of 512).
  for (size_t s = 0; s < scorers.size(); ++s) EXPECT_LE(best[s][1].cost, best[s][0].cost);
}

TEST(P05ManhattanMsac, LabelsPixelsWithinTheThresholdAfterDerotation) {
  const Eigen::Matrix3d R = YawPitchRoll(20.0, -10.0, 0.0);
  OrientedGrid grid;
  grid.width = 4;
  grid.height = 1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  grid.points.assign(4, Eigen::Vector3f(0, 0, 2));
  grid.normals = {(R * YawPitchRoll(0, 4.0, 0.0)).col(0).cast<float>(),      // 4 deg from X
                  (R * YawPitchRoll(0, 0.0, 6.0)).col(1).cast<float>(),      // 6 deg from Y
                  (-R.col(2)).cast<float>(),                                 // Z, flipped sign
                  Eigen::Vector3f(nan, nan, nan)};
  const std::vector<ManhattanLabel> labels = LabelPixels(grid, R, 5.0);
  EXPECT_EQ(labels, (std::vector<ManhattanLabel>{ManhattanLabel::kX, ManhattanLabel::kNone, ManhattanLabel::kZ,
                                                 ManhattanLabel::kNone}));
}

}  // namespace
}  // namespace perceptbench::p05
