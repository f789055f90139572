#include "experiments/evaluators/place_recognition_metrics.h"

#include <gtest/gtest.h>

namespace perceptbench::evaluators {
namespace {

std::vector<Eigen::Vector3d> Database() { return {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}}; }

TEST(PlaceRecognitionMetricsTest, HandComputedCurve) {
  // Within 2 m: q0 right, q1 wrong, q2 right, q3 has no true match (wrong), q4 returns nothing.
  const std::vector<PlaceQuery> q = {{{0.5, 0, 0}, 0, 0.9},
                                     {{10.5, 0, 0}, 2, 0.8},
                                     {{20.2, 0, 0}, 2, 0.7},
                                     {{100, 0, 0}, 1, 0.6},
                                     {{30, 0, 0}, -1, 0.0}};
  const PlaceRecognitionCurve c = EvaluatePlaceRecognition(Database(), q, 2.0).value();
  EXPECT_EQ(c.num_queries, 5u);
  EXPECT_EQ(c.num_with_true_match, 4u);  // q0, q1, q2, q4
  EXPECT_EQ(c.num_correct, 2u);
  ASSERT_EQ(c.points.size(), 4u);
  const double precision[4] = {1.0, 0.5, 2.0 / 3.0, 0.5}, recall[4] = {0.25, 0.25, 0.5, 0.5};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(c.points[i].precision, precision[i], 1e-12) << i;
    EXPECT_NEAR(c.points[i].recall, recall[i], 1e-12) << i;
  }
  EXPECT_DOUBLE_EQ(c.points[0].threshold, 0.9);
  EXPECT_NEAR(c.auc, 0.25 * 1.0 + 0.25 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.recall_at_100_precision, 0.25, 1e-12);
}

TEST(PlaceRecognitionMetricsTest, AllWrongGivesZeroCurve) {
  const std::vector<PlaceQuery> q = {{{0, 0, 0}, 1, 0.9}, {{10, 0, 0}, 0, 0.4}};
  const PlaceRecognitionCurve c = EvaluatePlaceRecognition(Database(), q, 1.0).value();
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[1].precision, 0.0);
  EXPECT_EQ(c.auc, 0.0);
  EXPECT_EQ(c.recall_at_100_precision, 0.0);
}

TEST(PlaceRecognitionMetricsTest, BadInputIsNamed) {
  EXPECT_FALSE(EvaluatePlaceRecognition(Database(), {{{0, 0, 0}, 7, 0.9}}, 1.0).ok());
  EXPECT_FALSE(EvaluatePlaceRecognition(Database(), {{{0, 0, 0}, 0, 0.9}}, -1.0).ok());
  const Result<PlaceRecognitionCurve> none = EvaluatePlaceRecognition(Database(), {{{55, 0, 0}, 0, 0.9}}, 1.0);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("no query has a true match"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::evaluators
