// Claims with verdicts (experiments/families/kit/claims.h) and the intervals that decide them
// (experiments/evaluators/proportion_intervals.h), against the published worked examples.
#include "experiments/families/kit/claims.h"

#include <gtest/gtest.h>

#include "experiments/evaluators/proportion_intervals.h"

namespace perceptbench::experiments::kit {
namespace {

// Newcombe, "Two-sided confidence intervals for the single proportion", Stat. Med. 17 (1998), Table I:
// 81/263, Wilson score interval 0.2553 to 0.3662.
TEST(ProportionIntervalsTest, WilsonMatchesNewcombesExample) {
  const auto w = evaluators::WilsonInterval(81, 263);
  EXPECT_NEAR(w.low, 0.2553, 5e-5);
  EXPECT_NEAR(w.high, 0.3662, 5e-5);
  const auto zero = evaluators::WilsonInterval(0, 10);
  EXPECT_EQ(zero.low, 0.0);
  EXPECT_NEAR(zero.high, 0.2775, 5e-5);
  const auto empty = evaluators::WilsonInterval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(ProportionIntervalsTest, WilsonMatchesTheClosedForm) {
  // Reference values from the formula (Wilson 1927) evaluated independently in Python.
  const auto a = evaluators::WilsonInterval(26, 31);
  EXPECT_NEAR(a.low, 0.673656, 1e-6);
  EXPECT_NEAR(a.high, 0.929074, 1e-6);
  const auto b = evaluators::WilsonInterval(31, 31);
  EXPECT_NEAR(b.low, 0.889745, 1e-6);
  EXPECT_DOUBLE_EQ(b.high, 1.0);
  const auto c = evaluators::WilsonInterval(5, 10);
  EXPECT_NEAR(c.low, 0.236593, 1e-6);
  EXPECT_NEAR(c.high, 0.763407, 1e-6);
  const auto none = evaluators::WilsonInterval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

// Newcombe, "Interval estimation for the difference between independent proportions", Stat. Med. 17
// (1998), Table II example (a): 56/70 - 48/80 = 0.2, method 10 interval 0.0524 to 0.3339.
TEST(ProportionIntervalsTest, NewcombeDifferenceMatchesThePublishedExample) {
  const auto d = evaluators::NewcombeDifferenceInterval(56, 70, 48, 80);
  EXPECT_NEAR(d.low, 0.0524, 5e-5);
  EXPECT_NEAR(d.high, 0.3339, 5e-5);
}

TEST(ClaimsTest, HigherProportionVerdictFollowsTheInterval) {
  const auto confirmed = ClaimHigherProportion("a_beats_b", "A beats B", {"A", 56, 70}, {"B", 48, 80});
  EXPECT_EQ(confirmed.verdict, reports::ClaimVerdict::kConfirmed);
  EXPECT_NEAR(*confirmed.deciding_value, 20.0, 1e-9);
  EXPECT_NEAR(*confirmed.interval_low, 5.24, 5e-3);
  EXPECT_EQ(confirmed.unit, "points");
  EXPECT_NE(confirmed.evidence.find("A 56/70 vs B 48/80"), std::string::npos) << confirmed.evidence;

  const auto refuted = ClaimHigherProportion("b_beats_a", "B beats A", {"B", 48, 80}, {"A", 56, 70});
  EXPECT_EQ(refuted.verdict, reports::ClaimVerdict::kRefuted);
  // 26/31 vs 21/31 (p01 Table I's paper counts): a 16-point lead that 31 objects cannot decide.
  const auto small = ClaimHigherProportion("cvfh", "CVFH beats VFH", {"CVFH", 26, 31}, {"VFH", 21, 31});
  EXPECT_EQ(small.verdict, reports::ClaimVerdict::kInconclusive);
}

TEST(ClaimsTest, MeanDifferenceVerdictFollowsTheDirection) {
  const Mean noisy{"with noise", {10, 107.0, 5.0}}, plain{"without", {10, 97.0, 5.0}};
  // Difference 10, standard error sqrt(2.5 + 2.5) = 2.236: interval [5.62, 14.38].
  const auto more = ClaimMeanDifference("more_nodes", "noise grows the network", noisy, plain, true, "nodes");
  EXPECT_EQ(more.verdict, reports::ClaimVerdict::kConfirmed);
  EXPECT_NEAR(*more.interval_low, 10 - 1.959963984540054 * std::sqrt(5.0), 1e-9);
  const auto fewer = ClaimMeanDifference("fewer_nodes", "noise shrinks the network", noisy, plain, false, "nodes");
  EXPECT_EQ(fewer.verdict, reports::ClaimVerdict::kRefuted);
  const Mean wide{"wide", {3, 100.0, 30.0}};
  EXPECT_EQ(ClaimMeanDifference("x", "x", wide, plain, true, "nodes").verdict, reports::ClaimVerdict::kInconclusive);
  // One sample a side: its sd of 0 is no spread estimate, so no interval and no verdict.
  const Mean one_a{"a", {1, 5.0, 0.0}}, one_b{"b", {1, 1.0, 0.0}};
  const auto single = ClaimMeanDifference("single", "a above b", one_a, one_b, true, "deg");
  EXPECT_EQ(single.verdict, reports::ClaimVerdict::kInconclusive);
  EXPECT_FALSE(single.interval_low.has_value());
  EXPECT_DOUBLE_EQ(*single.deciding_value, 4.0);
  EXPECT_NE(single.evidence.find("fewer than 2 samples"), std::string::npos) << single.evidence;
}

TEST(ClaimsTest, VerdictFromIntervalIsExclusiveAtTheBoundary) {
  EXPECT_EQ(VerdictFromInterval(0.0, 1.0, true), reports::ClaimVerdict::kInconclusive);
  EXPECT_EQ(VerdictFromInterval(-1.0, 0.0, false), reports::ClaimVerdict::kInconclusive);
  EXPECT_EQ(VerdictFromInterval(-1.0, -0.5, false), reports::ClaimVerdict::kConfirmed);
}

}  // namespace
}  // namespace perceptbench::experiments::kit
