#include "experiments/evaluators/curve_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace perceptbench::evaluators {
namespace {

// 6 samples, 3 positive: scores 0.9+ 0.8+ 0.7- 0.6+ 0.55- 0.4-  (+ = positive).
const std::vector<double> kScores = {0.9, 0.8, 0.7, 0.6, 0.55, 0.4};
const std::vector<bool> kPositive = {true, true, false, true, false, false};

TEST(CurveMetricsTest, TrapezoidArea) {
  EXPECT_DOUBLE_EQ(*TrapezoidArea({0, 1, 2}, {0, 1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(*TrapezoidArea({2, 1, 0}, {0, 1, 0}), 1.0);  // decreasing x: still positive (sklearn auc)
  EXPECT_DOUBLE_EQ(*TrapezoidArea({0, 0, 1}, {0, 1, 1}), 1.0);  // vertical step
  EXPECT_FALSE(TrapezoidArea({0, 2, 1}, {0, 1, 0}).ok());
  EXPECT_FALSE(TrapezoidArea({0}, {0}).ok());
  EXPECT_FALSE(TrapezoidArea({0, 1}, {0}).ok());
  EXPECT_FALSE(TrapezoidArea({0, std::nan("")}, {0, 1}).ok());
}

TEST(CurveMetricsTest, RocByHand) {
  // Cumulative (FP/3, TP/3) by decreasing score: (0,0) at +inf, 0.9 (0,1/3), 0.8 (0,2/3), 0.7 (1/3,2/3),
  // 0.6 (1/3,1), 0.55 (2/3,1), 0.4 (1,1).
  // AUC = 1/3 * 2/3 + 1/3 * 1 + 1/3 * 1 = 8/9; cross-check by Mann-Whitney: of the 9 (positive, negative) pairs
  // 3 + 3 + 2 = 8 are ordered correctly.
  const Result<RocCurve> roc = ComputeRoc(kScores, kPositive);
  ASSERT_TRUE(roc.ok()) << roc.status().message();
  ASSERT_EQ(roc->points.size(), 7u);
  EXPECT_TRUE(std::isinf(roc->points[0].threshold));
  EXPECT_DOUBLE_EQ(roc->points[3].threshold, 0.7);
  EXPECT_DOUBLE_EQ(roc->points[3].false_positive_rate, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(roc->points[3].true_positive_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(roc->points.back().false_positive_rate, 1.0);
  EXPECT_DOUBLE_EQ(roc->points.back().true_positive_rate, 1.0);
  EXPECT_NEAR(roc->auc, 8.0 / 9.0, 1e-15);
  EXPECT_EQ(roc->num_positive, 3u);
  EXPECT_EQ(roc->num_negative, 3u);
}

TEST(CurveMetricsTest, PrecisionRecallAndAveragePrecisionByHand) {
  // By decreasing threshold (P, R): 0.9 (1, 1/3), 0.8 (1, 2/3), 0.7 (2/3, 2/3), 0.6 (3/4, 1), 0.55 (3/5, 1),
  // 0.4 (1/2, 1). AP = sum (R_k - R_{k-1}) P_k = 1/3 * 1 + 1/3 * 1 + 0 + 1/3 * 3/4 = 11/12
  // (sklearn average_precision_score gives (1 + 1 + 0.75) / 3 = 0.91667 on this input).
  const Result<PrecisionRecallCurve> pr = ComputePrecisionRecall(kScores, kPositive);
  ASSERT_TRUE(pr.ok()) << pr.status().message();
  ASSERT_EQ(pr->points.size(), 6u);
  EXPECT_DOUBLE_EQ(pr->points[2].precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(pr->points[3].precision, 0.75);
  EXPECT_DOUBLE_EQ(pr->points[3].recall, 1.0);
  EXPECT_DOUBLE_EQ(pr->points.back().precision, 0.5);
  EXPECT_NEAR(pr->average_precision, 11.0 / 12.0, 1e-15);
}

TEST(CurveMetricsTest, TiedScoresFormOnePoint) {
  // Both samples at 0.5: a single step from (0,0) to (1,1) -> AUC 0.5; PR: one point (P 1/2, R 1) -> AP 0.5.
  const Result<RocCurve> roc = ComputeRoc({0.5, 0.5}, {true, false});
  ASSERT_TRUE(roc.ok());
  EXPECT_EQ(roc->points.size(), 2u);
  EXPECT_DOUBLE_EQ(roc->auc, 0.5);
  const Result<PrecisionRecallCurve> pr = ComputePrecisionRecall({0.5, 0.5}, {true, false});
  ASSERT_TRUE(pr.ok());
  EXPECT_EQ(pr->points.size(), 1u);
  EXPECT_DOUBLE_EQ(pr->average_precision, 0.5);
  // A perfect ranking has AUC 1 and AP 1.
  EXPECT_DOUBLE_EQ(ComputeRoc({0.9, 0.1}, {true, false})->auc, 1.0);
  EXPECT_DOUBLE_EQ(ComputePrecisionRecall({0.9, 0.1}, {true, false})->average_precision, 1.0);
}

TEST(CurveMetricsTest, DegenerateInputIsAStatus) {
  const Result<RocCurve> one_class = ComputeRoc({0.1, 0.2}, {true, true});
  ASSERT_FALSE(one_class.ok());
  EXPECT_NE(one_class.status().message().find("both positive and negative"), std::string::npos);
  EXPECT_FALSE(ComputeRoc({}, {}).ok());
  EXPECT_FALSE(ComputeRoc({0.1}, {true, false}).ok());
  EXPECT_FALSE(ComputeRoc({0.1, std::nan("")}, {true, false}).ok());
  EXPECT_FALSE(ComputePrecisionRecall({0.1, 0.2}, {false, false}).ok());
  EXPECT_FALSE(ComputePrecisionRecall({}, {}).ok());
  // Infinite scores are ordered like any other.
  EXPECT_DOUBLE_EQ(ComputeRoc({std::numeric_limits<double>::infinity(), 0.0}, {true, false})->auc, 1.0);
}

}  // namespace
}  // namespace perceptbench::evaluators
