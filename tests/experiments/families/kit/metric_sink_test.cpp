// Headline and timing metrics (experiments/families/kit/metric_sink.h).
#include "experiments/families/kit/metric_sink.h"

#include <gtest/gtest.h>

namespace perceptbench::experiments::kit {
namespace {

TEST(MetricSinkTest, TimingMetricsKeepTheirSamplesAndTakeTheMeanOrMedian) {
  reports::ExperimentReport report;
  MetricSink sink(&report);
  sink.Add("rate/a", 0.5, reports::Direction::kHigherIsBetter);
  sink.AddMeanTiming("fit_ms/a", {1.0, 2.0, 9.0});
  sink.AddMedianTiming("recognize_ms/a", {1.0, 9.0, 2.0, 4.0});  // numpy.median: (2 + 4) / 2
  sink.AddMeanTiming("none", {});
  sink.AddMedianTiming("none", {});
  ASSERT_EQ(report.metrics.size(), 3u);
  EXPECT_FALSE(report.metrics[0].is_timing);
  EXPECT_DOUBLE_EQ(report.metrics[1].value, 4.0);
  const reports::Metric& median = report.metrics[2];
  EXPECT_EQ(median.name, "recognize_ms/a");
  EXPECT_DOUBLE_EQ(median.value, 3.0);
  EXPECT_TRUE(median.is_timing);
  EXPECT_EQ(median.direction, reports::Direction::kLowerIsBetter);
  EXPECT_EQ(median.repeats, (std::vector<double>{1.0, 9.0, 2.0, 4.0}));
}

TEST(MetricSinkTest, ATimingOfItsOwnValueKeepsItsSamples) {
  reports::ExperimentReport report;
  MetricSink sink(&report);
  sink.AddTiming("t_point_us/m", 2.5, std::vector<double>{1.0, 4.0});  // e.g. total time / total points
  ASSERT_EQ(report.metrics.size(), 1u);
  const reports::Metric& m = report.metrics[0];
  EXPECT_EQ(m.value, 2.5);
  EXPECT_TRUE(m.is_timing);
  EXPECT_EQ(m.direction, reports::Direction::kLowerIsBetter);
  EXPECT_EQ(m.repeats, (std::vector<double>{1.0, 4.0}));
}

}  // namespace
}  // namespace perceptbench::experiments::kit
