#include "experiments/evaluators/localization_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/test_support.h"

namespace perceptbench::evaluators {
namespace {

// Ground truth at x = t (t = 0..4 s); the estimate off by `dy[k]` in y, the pose at t = 1 turned 90 deg.
void MakeCase(Trajectory* gt, Trajectory* est) {
  const double dy[5] = {3.0, 0.2, 1.0, 0.3, 0.1};
  for (int k = 0; k < 5; ++k) {
    StampedPose g;
    g.timestamp_s = k;
    g.translation = Eigen::Vector3d(k, 0, 0);
    gt->push_back(g);
    StampedPose e = g;
    e.timestamp_s = k + 0.01;  // associated within the default 0.02 s
    e.translation.y() = dy[k];
    if (k == 1) e.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(test_support::kPi / 2, Eigen::Vector3d::UnitZ()));
    est->push_back(e);
  }
}

TEST(LocalizationMetricsTest, ErrorOverTimeIsPerEstimatePose) {
  Trajectory gt, est;
  MakeCase(&gt, &est);
  const std::vector<LocalizationError> e = LocalizationErrorOverTime(gt, est).value();
  ASSERT_EQ(e.size(), 5u);
  EXPECT_DOUBLE_EQ(e[0].time_s, 0.01);
  EXPECT_NEAR(e[0].translation_m, 3.0, 1e-12);
  EXPECT_NEAR(e[2].translation_m, 1.0, 1e-12);
  EXPECT_NEAR(e[1].rotation_deg, 90.0, 1e-9);
  EXPECT_NEAR(e[3].rotation_deg, 0.0, 1e-9);
  // A pose without a ground-truth partner within the window has no error.
  est[4].timestamp_s = 4.5;
  EXPECT_EQ(LocalizationErrorOverTime(gt, est).value().size(), 4u);
  EXPECT_FALSE(LocalizationErrorOverTime(gt, est, -1.0).ok());
}

TEST(LocalizationMetricsTest, ConvergesWhenTheErrorStaysBelow) {
  Trajectory gt, est;
  MakeCase(&gt, &est);
  const std::vector<LocalizationError> e = LocalizationErrorOverTime(gt, est).value();
  ConvergenceCriteria c;
  c.max_translation_m = 0.5;
  c.within_s = 3.0;
  const LocalizationOutcome o = EvaluateConvergence(e, c).value();
  EXPECT_DOUBLE_EQ(o.first_below_s, 1.0);  // t = 1.01 is below, t = 2.01 is not again
  EXPECT_DOUBLE_EQ(o.converged_s, 3.0);    // from t = 3.01 to the end
  EXPECT_TRUE(o.success);
  EXPECT_NEAR(o.mean_translation_after_m, 0.2, 1e-12);
  EXPECT_EQ(o.frames, 5u);
  c.within_s = 2.5;
  EXPECT_FALSE(EvaluateConvergence(e, c).value().success);
  // The rotation criterion: the 90 degree pose at t = 1 no longer meets it.
  c.max_rotation_deg = 10.0;
  EXPECT_DOUBLE_EQ(EvaluateConvergence(e, c).value().first_below_s, 3.0);
}

TEST(LocalizationMetricsTest, NeverConvergedIsNaNAndNoSuccess) {
  std::vector<LocalizationError> e = {{0.0, 0.1, 0.0}, {1.0, 2.0, 0.0}};
  const LocalizationOutcome o = EvaluateConvergence(e).value();
  EXPECT_DOUBLE_EQ(o.first_below_s, 0.0);
  EXPECT_TRUE(std::isnan(o.converged_s));
  EXPECT_FALSE(o.success);
  EXPECT_FALSE(EvaluateConvergence({}).ok());
  e[1].time_s = -1.0;
  EXPECT_FALSE(EvaluateConvergence(e).ok());
}

}  // namespace
}  // namespace perceptbench::evaluators
