// experiments/evaluators/keypoint_metrics.h on a hand-computed case: view b is view a shifted by 10 px
// to the right, and a's points with u >= 50 are not seen in b (so b's points with u >= 60 are not seen
// in a); plus the dense map's interpolation.
#include "experiments/evaluators/keypoint_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::evaluators {
namespace {

std::optional<ImagePoint> KpShiftAToB(const ImagePoint& p) {
  if (p.u >= 50) return std::nullopt;
  return ImagePoint{p.u + 10, p.v};
}
std::optional<ImagePoint> KpShiftBToA(const ImagePoint& p) {
  if (p.u >= 60) return std::nullopt;
  return ImagePoint{p.u - 10, p.v};
}

// a0 (5,5) -> (15,5); a1 (20,20) -> (30,20); a2 (30,30) -> (40,30); a3 (70,10) not seen in b.
// b0 (15,5) at 0 px of a0; b1 (31,20.5) at sqrt(1 + 0.25) = 1.118 px of a1; b2 (40,33) at 3 px of a2;
// b3 (100,100) not seen in a; b4 (15.5,5) at 0.5 px of a0.
const std::vector<ImagePoint> kKpA{{5, 5}, {20, 20}, {30, 30}, {70, 10}};
const std::vector<ImagePoint> kKpB{{15, 5}, {31, 20.5}, {40, 33}, {100, 100}, {15.5, 5}};

TEST(KeypointMetricsTest, RepeatabilityOfHandCase) {
  const Repeatability rep = KeypointRepeatability(kKpA, kKpB, KpShiftAToB, KpShiftBToA).value();
  EXPECT_EQ(rep.num_common_a, 3);  // a0, a1, a2
  EXPECT_EQ(rep.num_common_b, 4);  // b0, b1, b2, b4
  // Pairs within 1.5 px: (a0,b0) 0, (a0,b4) 0.5, (a1,b1) 1.118; one-to-one in increasing distance keeps
  // (a0,b0) and (a1,b1): repeatability = 2 / min(3, 4) = 0.666667.
  ASSERT_EQ(rep.correspondences.size(), 2u);
  EXPECT_EQ(rep.correspondences[0], std::make_pair(0, 0));
  EXPECT_EQ(rep.correspondences[1], std::make_pair(1, 1));
  EXPECT_NEAR(rep.repeatability, 2.0 / 3.0, 1e-12);
  // With a 3 px tolerance (a2,b2) joins: 3 / 3.
  KeypointMatchParams wide;
  wide.max_distance_px = 3.0;
  EXPECT_NEAR(KeypointRepeatability(kKpA, kKpB, KpShiftAToB, KpShiftBToA, wide).value().repeatability, 1.0, 1e-12);
  // No keypoint of a in the common part: undefined.
  const Repeatability none = KeypointRepeatability({{70, 10}}, kKpB, KpShiftAToB, KpShiftBToA).value();
  EXPECT_TRUE(none.undefined);
  EXPECT_TRUE(std::isnan(none.repeatability));
}

// Matches (distance): (a3,b3) 0.05 wrong (outside the common part), (a0,b4) 0.1 correct (0.5 px),
// (a2,b2) 0.2 wrong (3 px), (a1,b1) 0.3 correct (1.118 px).
const std::vector<DescriptorMatch> kKpMatches{{3, 3, 0.05}, {0, 4, 0.1}, {2, 2, 0.2}, {1, 1, 0.3}};

TEST(KeypointMetricsTest, MatchingScoreOfHandCase) {
  // 2 correct / min(3, 4) = 0.666667.
  EXPECT_NEAR(MatchingScore(kKpA, kKpB, kKpMatches, KpShiftAToB, KpShiftBToA).value(), 2.0 / 3.0, 1e-12);
  EXPECT_EQ(MatchingScore(kKpA, kKpB, {}, KpShiftAToB, KpShiftBToA).value(), 0.0);
}

TEST(KeypointMetricsTest, RecallVsOneMinusPrecisionOfHandCase) {
  const auto curve = RecallVsOneMinusPrecision(kKpA, kKpB, kKpMatches, KpShiftAToB, KpShiftBToA).value();
  // #correspondences = 2. By distance: 0.05 -> 0 correct, 1 false: recall 0, 1 - precision 1;
  // 0.1 -> 1, 1: 0.5, 0.5; 0.2 -> 1, 2: 0.5, 2/3; 0.3 -> 2, 2: 1, 0.5.
  ASSERT_EQ(curve.size(), 4u);
  const double recall[] = {0.0, 0.5, 0.5, 1.0};
  const double one_minus_precision[] = {1.0, 0.5, 2.0 / 3.0, 0.5};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(curve[i].max_distance, kKpMatches[i].distance);
    EXPECT_NEAR(curve[i].recall, recall[i], 1e-12) << i;
    EXPECT_NEAR(curve[i].one_minus_precision, one_minus_precision[i], 1e-12) << i;
  }
  // Equal distances enter together: one point for both.
  const auto tied = RecallVsOneMinusPrecision(kKpA, kKpB, {{0, 0, 1.0}, {2, 2, 1.0}}, KpShiftAToB, KpShiftBToA).value();
  ASSERT_EQ(tied.size(), 1u);
  EXPECT_EQ(tied[0].correct, 1);
  EXPECT_EQ(tied[0].wrong, 1);
}

TEST(KeypointMetricsTest, DenseMapInterpolatesAndFallsBackToNearest) {
  // 4 x 3 map, (u, v) -> (2u, v + 1) everywhere but pixel (3, 2).
  DenseCorrespondenceMap map(4, 3);
  for (int v = 0; v < 3; ++v) {
    for (int u = 0; u < 4; ++u) {
      if (u != 3 || v != 2) map.Set(u, v, {2.0 * u, v + 1.0});
    }
  }
  const auto inside = map({0.5, 0.25});  // bilinear: (2 x 0.5, 0.25 + 1)
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(inside->u, 1.0, 1e-12);
  EXPECT_NEAR(inside->v, 1.25, 1e-12);
  EXPECT_FALSE(map({2.5, 1.5}).has_value());  // a neighbour unset; the nearest, (3, 2), too
  const auto nearest = map({2.4, 1.6});       // nearest (2, 2) -> (4, 3)
  ASSERT_TRUE(nearest.has_value());
  EXPECT_EQ(nearest->u, 4.0);
  EXPECT_EQ(nearest->v, 3.0);
  const auto edge = map.AsFunction()({3.0, 0.0});  // (4, 0) is outside: nearest (3, 0) -> (6, 1)
  ASSERT_TRUE(edge.has_value());
  EXPECT_EQ(edge->u, 6.0);
  EXPECT_FALSE(map({-0.6, 0.0}).has_value());
}

TEST(KeypointMetricsTest, BadInputIsAnError) {
  KeypointMatchParams zero;
  zero.max_distance_px = 0.0;
  EXPECT_FALSE(KeypointRepeatability(kKpA, kKpB, KpShiftAToB, KpShiftBToA, zero).ok());
  EXPECT_FALSE(KeypointRepeatability({{NAN, 1}}, kKpB, KpShiftAToB, KpShiftBToA).ok());
  EXPECT_FALSE(MatchingScore(kKpA, kKpB, {{4, 0, 0.1}}, KpShiftAToB, KpShiftBToA).ok());
  EXPECT_FALSE(RecallVsOneMinusPrecision(kKpA, kKpB, {{0, 0, NAN}}, KpShiftAToB, KpShiftBToA).ok());
  EXPECT_FALSE(RecallVsOneMinusPrecision({{70, 10}}, kKpB, {}, KpShiftAToB, KpShiftBToA).ok());  // no correspondence
}

}  // namespace
}  // namespace perceptbench::evaluators
