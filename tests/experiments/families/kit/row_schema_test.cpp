// Typed rows (experiments/families/kit/row_schema.h, trial_rows.h, row_index.h): fields write and read
// the row's maps, undeclared keys are caught, rows are grouped and summarised; timing metrics.
#include "experiments/families/kit/row_schema.h"

#include <gtest/gtest.h>

#include <cmath>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trial_rows.h"

namespace perceptbench::experiments::kit {
namespace {

TEST(RowSchemaTest, FieldsWriteAndReadTheirColumns) {
  RowSchema schema;
  const LabelField category = schema.Label("category", "class");
  const ValueField nodes = schema.Value("nodes", "neurons", "network size");
  const TimingField fit = schema.Timing("fit", "fit time");
  reports::ResultRow row;
  EXPECT_FALSE(nodes.Get(row).has_value());
  EXPECT_EQ(category.Get(row), "");
  nodes.Set(&row, 97);
  category.Set(&row, "cup");
  fit.Set(&row, 1.5);
  EXPECT_EQ(row.values.at("nodes"), 97);
  EXPECT_EQ(row.labels.at("category"), "cup");
  EXPECT_EQ(row.timings_ms.at("fit"), 1.5);
  EXPECT_EQ(*nodes.Get(row), 97);
  EXPECT_TRUE(schema.CheckRow(row).ok());
  ASSERT_EQ(schema.fields().size(), 3u);
  EXPECT_EQ(schema.fields()[1].unit, "neurons");
}

TEST(RowSchemaTest, UndeclaredKeysAndKindsAreCaught) {
  RowSchema schema;
  schema.Value("nodes", "", "");
  const auto trace = schema.ValueFamily("eps_g@e", "eps_g@e<epoch>", "m", "trace");
  reports::ResultRow row;
  row.trial_id = "model=cup_00";
  row.method = "gng";
  trace.At("eps_g@e010").Set(&row, 0.1);
  EXPECT_TRUE(schema.CheckRow(row).ok());
  row.values["node"] = 1;  // a typo
  const Status typo = schema.CheckRow(row);
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.message().find("value 'node' is not declared"), std::string::npos) << typo.message();
  EXPECT_NE(typo.message().find("model=cup_00 / gng"), std::string::npos);
  row.values.erase("node");
  row.labels["nodes"] = "x";  // declared as a value, written as a label
  EXPECT_FALSE(schema.CheckRow(row).ok());
}

TEST(RowSchemaTest, KeyedFieldOutsideItsFamilyIsAProgrammerError) {
  RowSchema schema;
  const auto trace = schema.ValueFamily("eps_g@e", "eps_g@e<epoch>", "m", "trace");
  EXPECT_DEATH(trace.At("nodes"), "not in family");
  schema.Value("nodes", "", "");
  EXPECT_DEATH(schema.Value("nodes", "", ""), "declared twice");
}

TEST(RowSchemaTest, EntriesListAKeyedFamilyInKeyOrderWithoutItsPrefix) {
  RowSchema schema;
  const auto stage = schema.TimingFamily("stage.", "stage.<name>", "stage times");
  const auto trace = schema.ValueFamily("eps_g@e", "eps_g@e<epoch>", "m", "trace");
  reports::ResultRow row;
  stage.At("stage.icp").Set(&row, 4.0);
  stage.At("stage.crh").Set(&row, 1.5);
  row.timings_ms["stagex"] = 9.0;  // shares no prefix with the family
  row.timings_ms["recognize"] = 7.0;
  trace.At("eps_g@e002").Set(&row, 0.2);
  row.values["eps_g_final"] = 0.1;
  const auto stages = Entries(row, stage);
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0], (std::pair<std::string, double>{"crh", 1.5}));
  EXPECT_EQ(stages[1], (std::pair<std::string, double>{"icp", 4.0}));
  const auto traces = Entries(row, trace);
  ASSERT_EQ(traces.size(), 1u);
  EXPECT_EQ(traces[0], (std::pair<std::string, double>{"002", 0.2}));
  EXPECT_TRUE(Entries(reports::ResultRow{}, stage).empty());
}

TEST(TrialRowsTest, RowsCarryTheTrialAndFailuresNameTheReason) {
  TrialRows rows("model=cup_00", {{"category", "cup"}});
  reports::ResultRow ok = rows.Start("gng");
  EXPECT_EQ(ok.trial_id, "model=cup_00");
  EXPECT_EQ(ok.labels.at("category"), "cup");
  rows.Add(ok);
  reports::ResultRow bad = rows.Start("gp3");
  MarkFailed(&bad, InvalidInput("empty cloud"), "ground truth");
  rows.Add(bad);
  auto taken = rows.Take();
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[1].status, reports::RowStatus::kFailed);
  EXPECT_EQ(taken[1].message, "ground truth: empty cloud");
  TrialRows none("model=cup_01", {});
  auto failed = none.FailAll({"a", "b"}, NotFound("no mesh"));
  ASSERT_EQ(failed.size(), 2u);
  EXPECT_EQ(failed[1].method, "b");
  EXPECT_EQ(failed[1].message, "no mesh");
}

TEST(RowIndexTest, GroupsOkRowsAndSummarises) {
  RowSchema schema;
  const LabelField group = schema.Label("group", "");
  const ValueField x = schema.Value("x", "", "");
  std::vector<reports::ResultRow> rows(5);
  const double xs[] = {1, 2, 3, 10, 0};
  const char* groups[] = {"g1", "g1", "g1", "g2", "g2"};
  for (int i = 0; i < 5; ++i) {
    rows[i].method = "m";
    group.Set(&rows[i], groups[i]);
    x.Set(&rows[i], xs[i]);
  }
  rows[4].status = reports::RowStatus::kFailed;
  const RowIndex index(rows, &group);
  EXPECT_EQ(index.Ok("m", "g1").size(), 3u);
  EXPECT_EQ(index.Ok("m", "g2").size(), 1u);
  EXPECT_EQ(index.Ok("other", "g1").size(), 0u);
  EXPECT_EQ(index.Failed("m"), 1);
  ASSERT_EQ(index.FailedRows("m", "g2").size(), 1u);
  EXPECT_EQ(index.FailedRows("m", "g2")[0], &rows[4]);
  EXPECT_TRUE(index.FailedRows("m", "g1").empty());
  EXPECT_TRUE(index.FailedRows("other").empty());
  EXPECT_EQ(index.AllOk("m").size(), 4u);
  EXPECT_EQ(index.Groups("m"), (std::vector<std::string>{"g1", "g2"}));
  const auto s = Summarize(index.Ok("m", "g1"), x);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->n, 3u);
  EXPECT_DOUBLE_EQ(s->mean, 2.0);
  EXPECT_DOUBLE_EQ(s->sd, 1.0);
  EXPECT_EQ(Summarize(index.Ok("m", "g2"), x)->sd, 0.0);
  EXPECT_FALSE(Summarize({}, x).has_value());
}

TEST(MetricSinkTest, MedianTimingKeepsItsSamples) {
  reports::ExperimentReport report;
  MetricSink sink(&report);
  sink.AddMedianTiming("classify_ms/a", {4.0, 1.0, 3.0, 2.0});
  sink.AddMedianTiming("classify_ms/none", {});
  ASSERT_EQ(report.metrics.size(), 1u);
  EXPECT_DOUBLE_EQ(report.metrics[0].value, 2.5);
  EXPECT_TRUE(report.metrics[0].is_timing);
  EXPECT_EQ(report.metrics[0].direction, reports::Direction::kLowerIsBetter);
  EXPECT_EQ(report.metrics[0].repeats, (std::vector<double>{4.0, 1.0, 3.0, 2.0}));
}

TEST(RowIndexTest, KeepsFailedRowsPerGroupAndSelectsByValue) {
  RowSchema schema;
  const LabelField group = schema.Label("group", "");
  const ValueField sigma = schema.Value("sigma_mm", "mm", "");
  std::vector<reports::ResultRow> rows(5);
  const char* groups[] = {"g1", "g1", "g2", "g2", "g2"};
  const double sigmas[] = {0.5, 1.0, 0.5, 0.5, 1.0};
  for (int i = 0; i < 5; ++i) {
    rows[i].trial_id = "t" + std::to_string(i);
    rows[i].method = "m";
    group.Set(&rows[i], groups[i]);
    sigma.Set(&rows[i], sigmas[i]);
  }
  rows[1].status = reports::RowStatus::kFailed;
  rows[3].status = reports::RowStatus::kFailed;
  rows[4].status = reports::RowStatus::kSkipped;
  const RowIndex index(rows, &group);
  ASSERT_EQ(index.FailedRows("m", "g1").size(), 1u);
  EXPECT_EQ(index.FailedRows("m", "g1")[0]->trial_id, "t1");
  ASSERT_EQ(index.FailedRows("m", "g2").size(), 1u);  // the skipped row is neither ok nor failed
  EXPECT_EQ(index.FailedRows("m", "g2")[0]->trial_id, "t3");
  EXPECT_TRUE(index.FailedRows("other").empty());
  const RowRefs ok_half = Where(index.Ok("m", "g2"), sigma, 0.5);
  ASSERT_EQ(ok_half.size(), 1u);
  EXPECT_EQ(ok_half[0]->trial_id, "t2");
  EXPECT_TRUE(Where(index.Ok("m", "g2"), sigma, 1.0).empty());
}

}  // namespace
}  // namespace perceptbench::experiments::kit
