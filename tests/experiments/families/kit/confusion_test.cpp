// Confusion figures and timing metrics of the kit (experiments/families/kit/confusion.h, metric_sink.h).
#include "experiments/families/kit/confusion.h"

#include <gtest/gtest.h>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_schema.h"

namespace perceptbench::experiments::kit {
namespace {

TEST(ConfusionFigureTest, CountsTruthAgainstPredictionWithFailuresInNone) {
  RowSchema schema;
  const LabelField truth = schema.Label("truth", "");
  const LabelField predicted = schema.Label("predicted", "");
  std::vector<reports::ResultRow> rows(5);
  const char* truths[] = {"a", "a", "b", "b", "b"};
  const char* predictions[] = {"a", "b", "b", "zebra", ""};
  for (int i = 0; i < 5; ++i) {
    truth.Set(&rows[i], truths[i]);
    if (*predictions[i]) predicted.Set(&rows[i], predictions[i]);
  }
  rows[2].status = reports::RowStatus::kFailed;  // a failed row counts as "(none)" even with a label
  RowRefs refs;
  for (const auto& r : rows) refs.push_back(&r);
  reports::ResultRow no_truth;
  refs.push_back(&no_truth);  // left out
  const reports::ConfusionMatrixFigure fig = ConfusionFigure("c", "title", {"a", "b"}, refs, truth, predicted);
  EXPECT_EQ(fig.id, "c");
  EXPECT_EQ(fig.labels, (std::vector<std::string>{"a", "b", "(none)"}));
  const std::vector<std::vector<double>> expected = {{1, 1, 0}, {0, 0, 3}, {0, 0, 0}};
  EXPECT_EQ(fig.counts, expected);
}

TEST(MetricSinkTest, TimingKeepsItsValueAndSamples) {
  reports::ExperimentReport report;
  MetricSink sink(&report);
  sink.AddTiming("t_point_us/m", 2.5, {1.0, 4.0});
  ASSERT_EQ(report.metrics.size(), 1u);
  const reports::Metric& m = report.metrics[0];
  EXPECT_EQ(m.name, "t_point_us/m");
  EXPECT_EQ(m.value, 2.5);
  EXPECT_TRUE(m.is_timing);
  EXPECT_EQ(m.direction, reports::Direction::kLowerIsBetter);
  EXPECT_EQ(m.repeats, (std::vector<double>{1.0, 4.0}));
}

}  // namespace
}  // namespace perceptbench::experiments::kit
