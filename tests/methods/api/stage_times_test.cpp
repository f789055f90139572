#include "methods/api/stage_times.h"

#include <gtest/gtest.h>

namespace perceptbench {
namespace {

TEST(StageTimesTest, AccumulatesInFirstRecordedOrder) {
  StageTimes t;
  t.Add("normals", 2.0);
  t.Add("descriptor", 3.0);
  t.Add("normals", 0.5);
  ASSERT_EQ(t.stages.size(), 2u);
  EXPECT_EQ(t.stages[0].stage, "normals");
  EXPECT_DOUBLE_EQ(t.stages[0].ms, 2.5);
  EXPECT_EQ(t.stages[1].stage, "descriptor");
  EXPECT_DOUBLE_EQ(t.Get("descriptor"), 3.0);
  EXPECT_DOUBLE_EQ(t.Get("absent"), 0.0);
  EXPECT_FALSE(t.Has("absent"));
  EXPECT_DOUBLE_EQ(t.TotalMs(), 5.5);

  StageTimes other;
  other.Add("search", 1.0);
  other.Add("normals", 1.0);
  t.Merge(other);
  ASSERT_EQ(t.stages.size(), 3u);
  EXPECT_DOUBLE_EQ(t.Get("normals"), 3.5);
  EXPECT_EQ(t.stages[2].stage, "search");
}

TEST(StageTimesTest, ScopedTimerRecordsOnceAndToleratesNull) {
  StageTimes t;
  {
    ScopedStageTimer timer(&t, "work");
    timer.Stop();
    timer.Stop();  // second Stop and the destructor add nothing
  }
  ASSERT_EQ(t.stages.size(), 1u);
  EXPECT_GE(t.Get("work"), 0.0);
  { ScopedStageTimer timer(nullptr, "ignored"); }
}

}  // namespace
}  // namespace perceptbench
