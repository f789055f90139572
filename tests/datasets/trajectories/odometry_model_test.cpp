#include "datasets/trajectories/odometry_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

using test_support::kPi;

TEST(OdometryModelTest, DeltasDecomposeAMotionAsTable56) {
  // From (0, 0, 0) to (1, 1, pi/2): turn 45 degrees, drive sqrt(2), turn 45 degrees.
  const OdometryDeltas d = OdometryDeltasOf({0, 0, 0}, {1, 1, kPi / 2});
  EXPECT_NEAR(d.rot1, kPi / 4, 1e-12);
  EXPECT_NEAR(d.trans, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.rot2, kPi / 4, 1e-12);
  const OdometryDeltas turn = OdometryDeltasOf({2, 3, 0.5}, {2, 3, -0.5});
  EXPECT_EQ(turn.rot1, 0.0);
  EXPECT_EQ(turn.trans, 0.0);
  EXPECT_NEAR(turn.rot2, -1.0, 1e-12);
}

TEST(OdometryModelTest, ZeroAlphasReproduceTheMotionInTheRobotsFrame) {
  Rng rng(1);
  // The odometer's frame differs from the pose estimate's: the relative motion carries over.
  const Eigen::Vector3d x = SampleMotionModelOdometry({0, 0, 0}, {1, 0, kPi / 2}, {5, 5, kPi / 2},
                                                      OdometryNoiseParams{0, 0, 0, 0}, rng);
  EXPECT_NEAR(x.x(), 5.0, 1e-12);
  EXPECT_NEAR(x.y(), 6.0, 1e-12);
  EXPECT_NEAR(x.z(), kPi, 1e-12);
}

TEST(OdometryModelTest, SampleMomentsMatchTheModel) {
  // Straight 1 m: rot1 = rot2 = 0, so trans ~ N(1, alpha3) and rot1, rot2 ~ N(0, alpha2).
  const OdometryNoiseParams a{0.0, 0.01, 0.04, 0.0};
  Rng rng(42);
  const int n = 200000;
  double sum_x = 0, sum_xx = 0, sum_th = 0, sum_thth = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = SampleMotionModelOdometry({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, a, rng);
    const double trans = std::hypot(x.x(), x.y());
    sum_x += trans, sum_xx += trans * trans, sum_th += x.z(), sum_thth += x.z() * x.z();
  }
  const double mean = sum_x / n, var = sum_xx / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.003);
  EXPECT_NEAR(var, 0.04, 0.001);
  EXPECT_NEAR(sum_th / n, 0.0, 0.002);
  EXPECT_NEAR(sum_thth / n, 2 * 0.01, 0.0005);  // theta' = rot1 + rot2, two independent N(0, alpha2)
}

TEST(OdometryModelTest, SimulatedOdometryIsSeededAndExactWithoutNoise) {
  Trajectory gt;
  for (int k = 0; k < 100; ++k) {
    const double a = 0.05 * k;
    Pose T = LookAt(Eigen::Vector3d(std::cos(a), std::sin(a), 1.0),
                    Eigen::Vector3d(std::cos(a) - std::sin(a), std::sin(a) + std::cos(a), 1.0), Eigen::Vector3d::UnitZ());
    gt.push_back(StampedPose::FromPose(k / 30.0, T));
  }
  const Trajectory exact = SimulateOdometry(gt, {0, 0, 0, 0}, 1);
  for (size_t k = 0; k < gt.size(); ++k) {
    EXPECT_EQ(exact[k].timestamp_s, gt[k].timestamp_s);
    EXPECT_NEAR((exact[k].translation - Eigen::Vector3d(gt[k].translation.x(), gt[k].translation.y(), 0)).norm(), 0, 1e-9);
    EXPECT_NEAR(PlanarPose(exact[k].pose(), false).z(), PlanarPose(gt[k].pose()).z(), 1e-9);
  }
  const Trajectory a = SimulateOdometry(gt, {}, StreamSeed(7, "trial_0", "odometry"));
  const Trajectory b = SimulateOdometry(gt, {}, StreamSeed(7, "trial_0", "odometry"));
  const Trajectory c = SimulateOdometry(gt, {}, StreamSeed(7, "trial_1", "odometry"));
  EXPECT_EQ(a.back().translation, b.back().translation);
  EXPECT_NE(a.back().translation, c.back().translation);
  EXPECT_GT((a.back().translation - exact.back().translation).norm(), 1e-4);  // the default alphas drift
}

}  // namespace
}  // namespace perceptbench
