#include "datasets/trajectories/visual_odometry_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "datasets/trajectories/odometry_model.h"

namespace perceptbench {
namespace {

// A base driving a 0.6 m/s arc at 10 Hz for `n` frames.
Trajectory ArcTruth(size_t n) {
  Trajectory t;
  Eigen::Vector3d p(1.0, 2.0, 0.3);
  for (size_t k = 0; k < n; ++k) {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(p.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
    t.push_back(StampedPose::FromPose(0.1 * double(k), T));
    p.z() += 0.02;
    p.x() += 0.06 * std::cos(p.z());
    p.y() += 0.06 * std::sin(p.z());
  }
  return t;
}

TEST(VisualOdometryModel, NoiseFreeReadingsAreTheTruthAndOutagesFreezeThem) {
  const Trajectory truth = ArcTruth(40);
  VisualOdometryNoiseParams exact;
  exact.mean_velocity_error_mps = 0.0;
  exact.yaw_rate_sigma_radps = 0.0;
  const VisualOdometryReadings r = SimulateVisualOdometry(truth, exact, 1);
  ASSERT_EQ(r.poses.size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k) {
    EXPECT_LT((r.poses[k].translation - truth[k].translation).norm(), 1e-9) << k;
    EXPECT_FALSE(r.outage[k]);
  }
  VisualOdometryNoiseParams lost = exact;
  lost.outages = {{1.0, 1.3}};  // frames 10, 11, 12
  const VisualOdometryReadings o = SimulateVisualOdometry(truth, lost, 1);
  for (size_t k = 0; k < truth.size(); ++k) EXPECT_EQ(o.outage[k], k >= 10 && k <= 12) << k;
  EXPECT_EQ(o.poses[12].translation, o.poses[9].translation) << "no motion reported in the outage";
  EXPECT_GT((o.poses[20].translation - truth[20].translation).norm(), 0.1) << "the lost motion stays lost";
}

// The mean magnitude of the per-step velocity error is the params' 0.08 m/s (5 % over 2000 steps).
TEST(VisualOdometryModel, VelocityErrorHasTheRequestedMean) {
  const Trajectory truth = ArcTruth(2001);
  const VisualOdometryReadings r = SimulateVisualOdometry(truth, VisualOdometryNoiseParams(), 7);
  double sum = 0.0;
  for (size_t k = 1; k < truth.size(); ++k) {
    const Eigen::Vector3d a = PlanarPose(truth[k - 1].pose(), false), b = PlanarPose(truth[k].pose(), false);
    const Eigen::Vector3d ra = PlanarPose(r.poses[k - 1].pose(), false), rb = PlanarPose(r.poses[k].pose(), false);
    // Both relative motions in their own previous frames.
    auto local = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
      const double c = std::cos(p.z()), s = std::sin(p.z());
      const Eigen::Vector2d d = q.head<2>() - p.head<2>();
      return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    };
    sum += (local(ra, rb) - local(a, b)).norm() / 0.1;
  }
  EXPECT_NEAR(sum / 2000.0, 0.08, 0.004);
}

TEST(VisualOdometryModel, ValidateNamesTheBadField) {
  VisualOdometryNoiseParams p;
  p.outages = {{2.0, 1.0}};
  EXPECT_NE(p.Validate().message().find("outages[0].end_s"), std::string::npos);
  p = VisualOdometryNoiseParams();
  p.mean_velocity_error_mps = -1.0;
  EXPECT_NE(p.Validate().message().find("mean_velocity_error_mps"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench
