#include "experiments/families/kit/classified_fields.h"

#include <gtest/gtest.h>

#include <string>

#include "datasets/core/status.h"

namespace perceptbench::experiments::kit {
namespace {

TimedClassification Outcome(const std::string& top, double classify_ms) {
  TimedClassification c;
  c.result.ranking.push_back(LabelScore{top, 1.0, 0.0, ""});
  c.result.times.stages.push_back({"descriptor", 2.5});
  c.classify_ms = classify_ms;
  return c;
}

TEST(ClassifiedFieldsTest, DeclaresTheCommonColumnsAndRecordsASuccess) {
  RowSchema schema;
  const ClassifiedFields f(&schema, {});
  reports::ResultRow row;
  EXPECT_TRUE(RecordOutcome(f, Outcome("cup", 4.0), "cup", &row));
  EXPECT_EQ(f.predicted.Get(row), "cup");
  EXPECT_EQ(f.correct.Get(row), 1.0);
  EXPECT_EQ(f.classify->Get(row), 4.0);
  EXPECT_EQ(row.timings_ms.at("stage.descriptor"), 2.5);
  f.points.Set(&row, 100);
  EXPECT_TRUE(schema.CheckRow(row).ok());

  reports::ResultRow wrong;
  EXPECT_TRUE(RecordOutcome(f, Outcome("box", 1.0), "cup", &wrong));
  EXPECT_EQ(f.correct.Get(wrong), 0.0);
}

TEST(ClassifiedFieldsTest, AFailureMarksTheRowAndFollowsTheOptionsForPredicted) {
  TimedClassification failed = Outcome("cup", 1.0);
  failed.result.status = InvalidInput("empty cloud");
  for (const bool empty : {false, true}) {
    RowSchema schema;
    ClassifiedFieldsOptions options;
    options.classify = false;
    options.empty_predicted_on_failure = empty;
    const ClassifiedFields f(&schema, options);
    EXPECT_FALSE(f.classify.has_value());
    reports::ResultRow row;
    EXPECT_FALSE(RecordOutcome(f, failed, "cup", &row));
    EXPECT_EQ(row.status, reports::RowStatus::kFailed);
    EXPECT_NE(row.message.find("empty cloud"), std::string::npos);
    EXPECT_EQ(f.predicted.Has(row), empty);
    EXPECT_FALSE(f.correct.Get(row).has_value());
    EXPECT_EQ(row.timings_ms.count("classify"), 0u);
    EXPECT_EQ(row.timings_ms.count("stage.descriptor"), 1u);
    EXPECT_TRUE(schema.CheckRow(row).ok());
  }
}

}  // namespace
}  // namespace perceptbench::experiments::kit
