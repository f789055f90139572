#include "experiments/families/kit/classification_summary.h"

#include <gtest/gtest.h>

namespace perceptbench::experiments::kit {
namespace {

reports::ResultRow Row(const std::string& method, const std::string& truth, const std::string& predicted,
                       reports::RowStatus status = reports::RowStatus::kOk) {
  reports::ResultRow r;
  r.method = method;
  r.status = status;
  r.labels["truth"] = truth;
  if (status == reports::RowStatus::kOk) r.labels["predicted"] = predicted;
  r.timings_ms["classify"] = predicted == "cup" ? 1.0 : 3.0;
  return r;
}

TEST(ClassificationSummaryTest, FailedRowsAreWrongSkippedRowsAreLeftOut) {
  RowSchema schema;
  const LabelField truth = schema.Label("truth", "");
  const LabelField predicted = schema.Label("predicted", "");
  const std::vector<reports::ResultRow> rows = {
      Row("a", "cup", "cup"), Row("a", "box", "cup"), Row("a", "box", "", reports::RowStatus::kFailed),
      Row("a", "cup", "", reports::RowStatus::kSkipped), Row("b", "cup", "box")};
  const ScoredLabels scored = CollectScored(rows, "a", truth, predicted);
  EXPECT_EQ(scored.truth, (std::vector<std::string>{"cup", "box", "box"}));
  EXPECT_EQ(scored.predicted, (std::vector<std::string>{"cup", "cup", ""}));

  auto cm = evaluators::MakeConfusionMatrix({"box", "cup"}, scored.truth, scored.predicted);
  ASSERT_TRUE(cm.ok()) << cm.status().message();
  const reports::ConfusionMatrixFigure fig = ConfusionFigure("c", "C", *cm);
  ASSERT_EQ(fig.labels, (std::vector<std::string>{"box", "cup", "(none)"}));
  ASSERT_EQ(fig.counts.size(), 3u);
  EXPECT_EQ(fig.counts[0], (std::vector<double>{0, 1, 1}));  // box: once cup, once failed
  EXPECT_EQ(fig.counts[1], (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(fig.counts[2], (std::vector<double>{0, 0, 0}));

  const reports::Table table = PerClassTable("t", "T", evaluators::MakeClassificationReport(*cm));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"cup", "0.5000", "1.0000", "0.6667", "1"}));

  const RowIndex index(rows);
  const reports::BarChartFigure bars = StageTimesChart("s", "S", index.Ok("a"));
  EXPECT_EQ(bars.labels, (std::vector<std::string>{"classify"}));
  ASSERT_EQ(bars.values.size(), 1u);
  EXPECT_DOUBLE_EQ(bars.values[0], 1.0);  // both ok rows of "a" predicted cup: 1 ms each
}

}  // namespace
}  // namespace perceptbench::experiments::kit
