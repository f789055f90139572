// BOP19 scoring rules (eval_bop19_pose.py, eval_calc_scores.py, pose_matching.py) on hand-made errors.
#include "experiments/evaluators/pose_recall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>
#include "tests/support/test_support.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using test_support::kNaN;

TEST(PoseRecallTest, BopThresholdsAreNumpyAranges) {
  const std::vector<double> mssd = BopMssdThresholds();
  ASSERT_EQ(mssd.size(), 10u);
  EXPECT_EQ(mssd.front(), 0.05);
  EXPECT_EQ(mssd.back(), 0.5);
  // numpy gives 0.05 + 2 * 0.05 = 0.15000000000000002, not the double nearest to 0.15.
  EXPECT_EQ(mssd[2], 0.05 + 2 * 0.05);
  EXPECT_GT(mssd[2], 0.15);
  const std::vector<double> mspd = BopMspdThresholds();
  ASSERT_EQ(mspd.size(), 10u);
  for (size_t i = 0; i < mspd.size(); ++i) EXPECT_EQ(mspd[i], 5.0 * (i + 1));
  EXPECT_EQ(BopVsdTaus(), mssd);
  EXPECT_EQ(BopVsdThresholds(), mssd);
  EXPECT_TRUE(NumpyArange(1, 1, 0.5).empty());
  EXPECT_EQ(NumpyArange(0, 1, 0.25), (std::vector<double>{0, 0.25, 0.5, 0.75}));
}

TEST(PoseRecallTest, NormalisationAsEvalCalcScores) {
  EXPECT_DOUBLE_EQ(NormalizeByDiameter(0.02, 0.1), 0.2);
  // MSPD of 10 px in a 1280-pixel-wide image counts as 10 * 640 / 1280 = 5 px.
  EXPECT_DOUBLE_EQ(NormalizeByImageWidth(10.0, 1280), 5.0);
  EXPECT_DOUBLE_EQ(NormalizeByImageWidth(10.0, 640), 10.0);
  EXPECT_TRUE(std::isnan(NormalizeByDiameter(1.0, 0.0)));
  EXPECT_TRUE(std::isnan(NormalizeByImageWidth(1.0, 0)));
}

TEST(PoseRecallTest, AverageRecallOverBopMssdThresholds) {
  // Diameter-normalised MSSD of 5 targets; the last has no estimate.
  // Strict e < th per threshold (0.05, 0.1, 0.15000000000000002, 0.2, ..., 0.5):
  //   0.05: {0}           -> 1     0.1: 1     0.15..: {0, 0.12, 0.15} -> 3 (0.15 < 0.15000000000000002)
  //   0.2, 0.25, 0.3, 0.35, 0.4: 3 each        0.45, 0.5: {+0.42} -> 4
  // Sum of counts 1 + 1 + 3 * 6 + 4 + 4 = 28 over 10 thresholds x 5 targets -> AR = 28 / 50 = 0.56.
  const std::vector<double> errors = {0.0, 0.12, 0.15, 0.42, kInf};
  EXPECT_DOUBLE_EQ(RecallAtThreshold(errors, 0.05), 0.2);
  EXPECT_DOUBLE_EQ(RecallAtThreshold(errors, BopMssdThresholds()[2]), 0.6);
  EXPECT_DOUBLE_EQ(RecallAtThreshold(errors, 0.0), 0.0);  // strict: an error of 0 is not < 0
  EXPECT_NEAR(AverageRecall(errors, BopMssdThresholds()), 0.56, 1e-15);
  // NaN (failed method) is never correct.
  EXPECT_DOUBLE_EQ(RecallAtThreshold({kNaN, 0.0}, 1.0), 0.5);
  EXPECT_TRUE(std::isnan(RecallAtThreshold({}, 0.1)));
  EXPECT_TRUE(std::isnan(AverageRecall(errors, {})));
}

TEST(PoseRecallTest, AverageRecallVsdIsTheMeanOverTausAndThresholds) {
  // 2 targets x 2 taus, thresholds {0.3, 0.6}:
  //   tau 0: errors {0.2, 0.5}: th 0.3 -> 1/2, th 0.6 -> 2/2;  tau 1: {0.4, 1.0}: 0/2, 1/2.
  //   mean of (0.5, 1, 0, 0.5) = 0.5.
  const Result<double> ar = AverageRecallVsd({{0.2, 0.4}, {0.5, 1.0}}, {0.3, 0.6});
  ASSERT_TRUE(ar.ok());
  EXPECT_DOUBLE_EQ(*ar, 0.5);
  EXPECT_FALSE(AverageRecallVsd({{0.2, 0.4}, {0.5}}, {0.3}).ok());
  EXPECT_TRUE(std::isnan(*AverageRecallVsd({}, {0.3})));
}

TEST(PoseRecallTest, GreedyMatchingFollowsPoseMatching) {
  // 2 GTs, 3 estimates (score; errors to GT 0, GT 1), threshold 0.25:
  //   e0 (0.9; 0.3, 0.1)   e1 (0.8; 0.05, 0.2)   e2 (0.95; 0.4, 0.15)
  // Visit by decreasing score: e2 takes GT 1 (0.15 < 0.25; GT 0 at 0.4 is too far), e0 finds GT 1 taken and
  // 0.3 >= 0.25 for GT 0 -> unmatched, e1 takes GT 0 (0.05).
  const std::vector<ScoredEstimate> ests = {{0.9, {0.3, 0.1}}, {0.8, {0.05, 0.2}}, {0.95, {0.4, 0.15}}};
  const Result<PoseMatches> m = MatchPosesGreedy(ests, 2, {}, 0.25);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->estimate_of_gt, (std::vector<int>{1, 2}));
  EXPECT_EQ(m->error_of_gt, (std::vector<double>{0.05, 0.15}));
  // GT 1 invalid (e.g. below visib_gt_min): only e1 -> GT 0 remains.
  const Result<PoseMatches> valid = MatchPosesGreedy(ests, 2, {true, false}, 0.25);
  EXPECT_EQ(valid->estimate_of_gt, (std::vector<int>{1, -1}));
  EXPECT_EQ(valid->error_of_gt[1], kInf);
  // Only the top-1 estimate (n_top = 1): e2 -> GT 1.
  EXPECT_EQ(MatchPosesGreedy(ests, 2, {}, 0.25, 1)->estimate_of_gt, (std::vector<int>{-1, 2}));
  // Equal scores keep input order (Python's sorted is stable): the first estimate gets the GT.
  const std::vector<ScoredEstimate> tied = {{0.5, {0.2}}, {0.5, {0.1}}};
  EXPECT_EQ(MatchPosesGreedy(tied, 1, {}, 0.25)->estimate_of_gt, (std::vector<int>{0}));
  // Equal errors: the lowest GT index wins (strict "<" against the best so far).
  EXPECT_EQ(MatchPosesGreedy({{1.0, {0.1, 0.1}}}, 2, {}, 0.25)->estimate_of_gt, (std::vector<int>{0, -1}));
  // An error equal to the threshold is not a match.
  EXPECT_EQ(MatchPosesGreedy({{1.0, {0.25}}}, 1, {}, 0.25)->estimate_of_gt, (std::vector<int>{-1}));
}

TEST(PoseRecallTest, GreedyMatchingRejectsMisshapenInput) {
  EXPECT_FALSE(MatchPosesGreedy({{1.0, {0.1}}}, 2, {}, 0.25).ok());
  EXPECT_FALSE(MatchPosesGreedy({}, 2, {true}, 0.25).ok());
  const Result<PoseMatches> none = MatchPosesGreedy({}, 2, {}, 0.25);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->estimate_of_gt, (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace perceptbench::evaluators
