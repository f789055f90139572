#include "experiments/evaluators/timing_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>
#include "tests/support/test_support.h"

namespace perceptbench::evaluators {
namespace {

using test_support::kNaN;

TEST(TimingStatsTest, QuantileUsesNumpyLinearInterpolation) {
  // {1, 2, 3, 4}: q = 0.5 -> h = 3 * 0.5 = 1.5 -> x[1] + 0.5 (x[2] - x[1]) = 2 + 0.5 = 2.5.
  //               q = 0.9 -> h = 3 * 0.9 = 2.7 -> x[2] + 0.7 (x[3] - x[2]) = 3 + 0.7 = 3.7.
  // (numpy.quantile([1, 2, 3, 4], [0.5, 0.9]) = [2.5, 3.7].) Input order must not matter.
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 1.0), 4.0);
  // 1..10: h = 9 * 0.9 = 8.1 -> 9 + 0.1 (10 - 9) = 9.1 (numpy.percentile(range(1, 11), 90) = 9.1).
  EXPECT_NEAR(P90({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), 9.1, 1e-12);
  // Odd count: the median is the middle element; even count: the mean of the two middle ones.
  EXPECT_DOUBLE_EQ(Median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(Median({5, 1, 3, 7}), 4.0);
  EXPECT_DOUBLE_EQ(Quantile({5}, 0.9), 5.0);
}

TEST(TimingStatsTest, MeanMinMaxStddev) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Mean(v), 2.5);
  EXPECT_DOUBLE_EQ(Min(v), 1.0);
  EXPECT_DOUBLE_EQ(Max(v), 4.0);
  // Squared deviations from 2.5: 2.25 + 0.25 + 0.25 + 2.25 = 5; / (n - 1 = 3) -> sqrt(5 / 3).
  EXPECT_DOUBLE_EQ(SampleStddev(v), std::sqrt(5.0 / 3.0));
}

TEST(TimingStatsTest, SummaryMatchesTheSingleFunctions) {
  const std::vector<double> v = {0.3, 0.1, 0.2, 0.5, 0.4};
  const TimingSummary s = SummarizeTimings(v);
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, Mean(v));
  EXPECT_DOUBLE_EQ(s.median, 0.3);
  // h = 4 * 0.9 = 3.6 -> 0.4 + 0.6 * (0.5 - 0.4) = 0.46.
  EXPECT_NEAR(s.p90, 0.46, 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 0.1);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
  EXPECT_DOUBLE_EQ(s.stddev, SampleStddev(v));
}

TEST(TimingStatsTest, EmptyAndNaNInputGiveNaN) {
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
  EXPECT_TRUE(std::isnan(Median({})));
  EXPECT_TRUE(std::isnan(Mean({})));
  EXPECT_TRUE(std::isnan(Min({})));
  EXPECT_TRUE(std::isnan(Max({})));
  EXPECT_TRUE(std::isnan(SampleStddev({1.0})));
  EXPECT_TRUE(std::isnan(Median({1.0, kNaN, 3.0})));
  EXPECT_TRUE(std::isnan(Min({1.0, kNaN})));
  const TimingSummary s = SummarizeTimings({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_TRUE(std::isnan(s.mean) && std::isnan(s.median) && std::isnan(s.p90) && std::isnan(s.min) &&
              std::isnan(s.max) && std::isnan(s.stddev));
}

TEST(TimingStatsDeathTest, QuantileOutsideUnitIntervalIsAProgrammerError) {
  EXPECT_DEATH(Quantile({1.0, 2.0}, 1.5), "outside");
}

TEST(TimingStatsTest, PeakMemoryCoversAResidentAllocation) {
  const double before = PeakMemoryMiB();
  ASSERT_GT(before, 0.0);
  // Touch 48 MiB so it is resident; the peak must then be at least that large.
  std::vector<char> block(48u << 20);
  for (size_t i = 0; i < block.size(); i += 4096) block[i] = 1;
  const double after = PeakMemoryMiB();
  EXPECT_GE(after, 48.0);
  EXPECT_GE(after, before);
  size_t touched = 0;
  for (size_t i = 0; i < block.size(); i += 4096) touched += block[i];
  EXPECT_EQ(touched, block.size() / 4096);  // keeps the writes observable
}

}  // namespace
}  // namespace perceptbench::evaluators
