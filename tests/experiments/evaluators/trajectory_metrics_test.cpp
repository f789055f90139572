#include "experiments/evaluators/trajectory_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include "tests/support/test_support.h"

namespace perceptbench::evaluators {
namespace {

using test_support::kPi;

// A wavy 3D path at `rate` Hz whose heading turns as it goes.
Trajectory Wavy(int n, double rate) {
  Trajectory t;
  for (int k = 0; k < n; ++k) {
    const double a = 0.05 * k;
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                 Eigen::AngleAxisd(0.2 * std::sin(a), Eigen::Vector3d::UnitX()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(2 * std::cos(a), 3 * std::sin(a), 0.5 * std::sin(3 * a));
    t.push_back(StampedPose::FromPose(100.0 + k / rate, T));
  }
  return t;
}

Pose SomeRigidMotion() {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(10, -4, 2.5);
  return T;
}

TEST(TrajectoryMetricsTest, AKnownRigidOffsetGivesZeroAteAndRpe) {
  const Trajectory gt = Wavy(200, 30);
  Trajectory est;
  for (const auto& p : gt) est.push_back(StampedPose::FromPose(p.timestamp_s, SomeRigidMotion() * p.pose()));
  const AteResult ate = AbsoluteTrajectoryError(gt, est).value();
  EXPECT_EQ(ate.translation_m.count, 200u);
  EXPECT_LT(ate.translation_m.rmse, 1e-9);
  EXPECT_LT(ate.translation_m.max, 1e-9);
  EXPECT_NEAR(ate.scale, 1.0, 1e-12);
  // S maps the estimate's world back to the ground truth's: the inverse of the offset.
  EXPECT_LT((ate.S - SomeRigidMotion().inverse().matrix()).cwiseAbs().maxCoeff(), 1e-9);
  const RpeResult rpe = RelativePoseError(gt, est, 1, false).value();
  EXPECT_EQ(rpe.translation_m.count, 199u);
  EXPECT_LT(rpe.translation_m.max, 1e-9);
  EXPECT_LT(rpe.rotation_deg.max, 1e-5);
}

TEST(TrajectoryMetricsTest, Sim3AlignmentRecoversAScaledEstimateSe3DoesNot) {
  const Trajectory gt = Wavy(200, 30);
  Trajectory est;
  for (const auto& p : gt) {
    Pose T = SomeRigidMotion() * p.pose();
    T.translation() *= 0.25;  // a monocular estimate at a quarter of the scale
    est.push_back(StampedPose::FromPose(p.timestamp_s, T));
  }
  const AteResult sim3 = AbsoluteTrajectoryError(gt, est, TrajectoryAlignment::kSim3).value();
  EXPECT_LT(sim3.translation_m.rmse, 1e-9);
  EXPECT_NEAR(sim3.scale, 4.0, 1e-9);
  EXPECT_GT(AbsoluteTrajectoryError(gt, est, TrajectoryAlignment::kSe3).value().translation_m.rmse, 0.5);
}

TEST(TrajectoryMetricsTest, HandComputedAteWhereTheBestAlignmentIsTheIdentity) {
  // Ground truth on a cross in z = 0; the estimate lifts one arm by +d and the other by -d. By
  // symmetry the optimal alignment is the identity, so every residual is d: RMSE = mean = max = d.
  const double d = 0.03;
  const Eigen::Vector3d g[4] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  const double lift[4] = {d, d, -d, -d};
  Trajectory gt, est;
  for (int i = 0; i < 4; ++i) {
    Pose T = Pose::Identity();
    T.translation() = g[i];
    gt.push_back(StampedPose::FromPose(i, T));
    T.translation().z() += lift[i];
    est.push_back(StampedPose::FromPose(i + 0.01, T));
  }
  const AteResult ate = AbsoluteTrajectoryError(gt, est).value();
  EXPECT_NEAR(ate.translation_m.rmse, d, 1e-12);
  EXPECT_NEAR(ate.translation_m.median, d, 1e-12);
  EXPECT_NEAR(ate.translation_m.std, 0.0, 1e-12);
}

TEST(TrajectoryMetricsTest, ConstantDriftGivesAComputableRpe) {
  // Ground truth: 1 m forward per frame at 10 Hz. Estimate: 1.1 m forward and 1 degree of extra yaw
  // per frame. Per frame: E = (Q^-1)(P) with Q = translate 1, P = translate 1.1 then yaw 1 degree:
  // |t(E)| = 0.1 m, angle(E) = 1 degree. Per second (10 frames): Q = translate 10; P = ten steps of
  // (1.1 m then 1 degree), so t(P) = 1.1 * sum_{k=0..9} (cos k deg, sin k deg).
  Trajectory gt, est;
  Pose P = Pose::Identity();
  Pose step = Pose::Identity();
  step.translation() = Eigen::Vector3d(1.1, 0, 0);
  step.linear() = Eigen::AngleAxisd(kPi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int k = 0; k < 50; ++k) {
    Pose Q = Pose::Identity();
    Q.translation() = Eigen::Vector3d(k, 0, 0);
    gt.push_back(StampedPose::FromPose(k * 0.1, Q));
    est.push_back(StampedPose::FromPose(k * 0.1, P));
    P = P * step;
  }
  const RpeResult frame = RelativePoseError(gt, est, 1, false).value();
  EXPECT_EQ(frame.translation_m.count, 49u);
  EXPECT_NEAR(frame.translation_m.rmse, 0.1, 1e-9);
  EXPECT_NEAR(frame.translation_m.max - frame.translation_m.min, 0.0, 1e-9);
  EXPECT_NEAR(frame.rotation_deg.mean, 1.0, 1e-6);
  const RpeResult second = RelativePoseError(gt, est, 1.0, true).value();
  Eigen::Vector2d t(0, 0);
  for (int k = 0; k < 10; ++k) t += 1.1 * Eigen::Vector2d(std::cos(k * kPi / 180), std::sin(k * kPi / 180));
  const double expected = (t - Eigen::Vector2d(10, 0)).norm();
  EXPECT_EQ(second.translation_m.count, 40u);  // i = 0..39 have a pose 1 s later (i + 10 <= 49)
  EXPECT_NEAR(second.translation_m.rmse, expected, 1e-9);
  EXPECT_NEAR(second.rotation_deg.rmse, 10.0, 1e-6);
}

TEST(TrajectoryMetricsTest, AssociationMatchesByClosestTimeOnce) {
  Trajectory a, b;
  for (double t : {0.0, 1.0, 2.0, 3.0}) a.push_back(StampedPose{t, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
  for (double t : {0.015, 1.005, 1.01, 2.5, 3.02}) b.push_back(StampedPose{t, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
  const auto pairs = AssociateByTimestamp(a, b, 0.02);
  const std::vector<std::pair<size_t, size_t>> expected = {{0, 0}, {1, 1}, {3, 4}};
  EXPECT_EQ(pairs, expected);
}

TEST(TrajectoryMetricsTest, TooFewOrDegenerateInputsAreErrors) {
  Trajectory line, gt = Wavy(10, 30);
  for (int k = 0; k < 10; ++k) {
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(k, 0, 0);
    line.push_back(StampedPose::FromPose(gt[k].timestamp_s, T));
  }
  EXPECT_FALSE(AbsoluteTrajectoryError(gt, line).ok());
  EXPECT_FALSE(AbsoluteTrajectoryError(gt, Trajectory{gt[0], gt[1]}).ok());
  EXPECT_FALSE(RelativePoseError(gt, gt, 0, false).ok());
  EXPECT_FALSE(RelativePoseError(gt, gt, 1.5, false).ok());
  EXPECT_FALSE(RelativePoseError(gt, gt, 100, true).ok());
}

}  // namespace
}  // namespace perceptbench::evaluators
