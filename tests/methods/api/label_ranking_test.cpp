#include "methods/api/label_ranking.h"

#include <gtest/gtest.h>

#include "methods/api/input_check.h"

namespace perceptbench {
namespace {

TEST(NearestPerLabelTest, KeepsTheClosestEntryPerLabelAndRanksNearestFirst) {
  NearestPerLabel best;
  best.Offer("mug", 0.5, "mug/v0");
  best.Offer("bowl", 0.2, "bowl/v0");
  best.Offer("mug", 0.1, "mug/v1");
  best.Offer("mug", 0.1, "mug/v2");  // equal distance: the first offered stays
  best.Offer("ball", 0.2, "ball/v0");
  const std::vector<LabelScore> r = best.Ranking();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].label, "mug");
  EXPECT_EQ(r[0].nearest_id, "mug/v1");
  EXPECT_DOUBLE_EQ(r[0].distance, 0.1);
  EXPECT_DOUBLE_EQ(r[0].score, -0.1);
  EXPECT_EQ(r[1].label, "ball");  // tie at 0.2 broken by label
  EXPECT_EQ(r[2].label, "bowl");
}

TEST(SortByScoreTest, HighestFirstTiesByLabel) {
  std::vector<LabelScore> r(3);
  r[0].label = "b", r[0].score = 1.0;
  r[1].label = "a", r[1].score = 1.0;
  r[2].label = "c", r[2].score = 2.0;
  SortByScore(&r);
  EXPECT_EQ(r[0].label, "c");
  EXPECT_EQ(r[1].label, "a");
  EXPECT_EQ(r[2].label, "b");
}

TEST(CheckTrainingSetTest, RejectsAnEmptySetAndEmptyLabelsNamingTheSample) {
  EXPECT_EQ(CheckTrainingSet("m", {}).message(), "m: no training samples");
  std::vector<LabeledSample> training(2);
  training[0].sample.id = "a", training[0].label = "x";
  training[1].sample.id = "b";
  const Status s = CheckTrainingSet("m", training);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "m: training sample 1 of 2 (\"b\", label \"\"): empty label");
  training[1].label = "y";
  EXPECT_TRUE(CheckTrainingSet("m", training).ok());
}

}  // namespace
}  // namespace perceptbench
