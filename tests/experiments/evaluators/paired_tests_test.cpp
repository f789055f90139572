// Reference values computed independently (Python, exact integer arithmetic and brute force over all
// 2^n sign patterns; math.erfc for the normal approximation) and written here.
#include "experiments/evaluators/paired_tests.h"

#include <gtest/gtest.h>

#include <vector>

namespace perceptbench::evaluators {
namespace {

TEST(McNemarExactTest, MatchesBinomialTailSums) {
  // 2 * (C(12,0) + C(12,1) + C(12,2)) / 2^12 = 158 / 4096.
  EXPECT_NEAR(McNemarExactP(10, 2), 0.03857421875, 1e-12);
  EXPECT_NEAR(McNemarExactP(2, 10), 0.03857421875, 1e-12);
  EXPECT_NEAR(McNemarExactP(0, 6), 0.03125, 1e-12);
  EXPECT_NEAR(McNemarExactP(3, 9), 0.14599609375, 1e-12);
  EXPECT_NEAR(McNemarExactP(20, 40), 0.01348929373119186, 1e-12);
}

TEST(McNemarExactTest, BalancedOrNoDiscordantTrialsGiveOne) {
  EXPECT_DOUBLE_EQ(McNemarExactP(5, 5), 1.0);
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
}

TEST(WilcoxonSignedRankTest, ExactForSmallUntiedSample) {
  // Hollander & Wolfe's depression scores (x = first visit, y = second; SciPy's wilcoxon example):
  // d = x - y; W+ = 40, W- = 5, two-sided exact p = 2 * 10 / 512.
  const std::vector<double> d = {0.952, -0.147, 1.022, 0.43, 0.62, 0.59, 0.49, -0.08, 0.01};
  const SignedRankResult r = WilcoxonSignedRank(d);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.n, 9);
  EXPECT_DOUBLE_EQ(r.w_plus, 40.0);
  EXPECT_DOUBLE_EQ(r.w_minus, 5.0);
  EXPECT_NEAR(r.p, 0.0390625, 1e-12);
}

TEST(WilcoxonSignedRankTest, TiesUseNormalApproximationWithTieAndContinuityCorrection) {
  // One zero (dropped), tie groups of |d|: {1 x4, 2 x4, 3 x3}; W+ = 86 of n = 14.
  const std::vector<double> d = {1, 1, 2, 2, 2, -1, 3, 3, -3, 4, 0, 5, -2, 6, 1};
  const SignedRankResult r = WilcoxonSignedRank(d);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 14);
  EXPECT_DOUBLE_EQ(r.w_plus, 86.0);
  EXPECT_NEAR(r.z, 2.0839796272372193, 1e-9);
  EXPECT_NEAR(r.p, 0.037162020440213765, 1e-9);
}

TEST(WilcoxonSignedRankTest, LargeSampleUsesNormalApproximation) {
  std::vector<double> d;
  for (int i = 1; i <= 60; ++i) d.push_back((i * 37 % 61 - 30) + 0.25 * (i % 3) + 0.001 * (i - 1));
  const SignedRankResult r = WilcoxonSignedRank(d);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 60);
  EXPECT_DOUBLE_EQ(r.w_plus, 960.0);
  EXPECT_NEAR(r.p, 0.7432206754804747, 1e-9);
}

TEST(WilcoxonSignedRankTest, AllOneSignIsTheSmallestExactP) {
  // Every one of 2^6 patterns but the all-positive and all-negative ones is less extreme: p = 2 / 64.
  const SignedRankResult r = WilcoxonSignedRank({0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.w_minus, 0.0);
  EXPECT_NEAR(r.p, 0.03125, 1e-12);
}

TEST(WilcoxonSignedRankTest, NoNonZeroDifferenceGivesOne) {
  const SignedRankResult r = WilcoxonSignedRank({0.0, 0.0});
  EXPECT_EQ(r.n, 0);
  EXPECT_DOUBLE_EQ(r.p, 1.0);
}

TEST(HolmAdjustTest, StepDownInInputOrder) {
  // Sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04 -> running max 0.06.
  const std::vector<double> adjusted = HolmAdjust({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-12);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-12);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-12);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(HolmAdjust({0.7, 0.6})[0], 1.0);  // capped at 1
  EXPECT_NEAR(HolmAdjust({0.2})[0], 0.2, 1e-12);     // one test: unchanged
}

}  // namespace
}  // namespace perceptbench::evaluators
