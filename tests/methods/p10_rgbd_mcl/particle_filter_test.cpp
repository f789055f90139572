#include "methods/p10_rgbd_mcl/particle_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::p10 {
namespace {

MotionParams NoiseFree() {
  MotionParams m;
  m.sigma2_x = m.sigma2_xdot = m.sigma2_xdot_failure = 0.0;
  m.sigma2_yaw = m.sigma2_yawdot = m.sigma2_yawdot_failure = 0.0;
  return m;
}

// Eqs. 3-7 without noise: the VO motion (v forward, w lateral, turn) rotated by the particle's yaw.
TEST(P10ParticleFilter, NoiseFreePropagationFollowsTheVo) {
  Rng rng(1);
  Particle p;
  p.pose = Eigen::Vector3d(1.0, 2.0, 0.5);
  VoStep vo;
  vo.v_m = 0.1, vo.w_m = 0.02, vo.yaw_rad = 0.05, vo.dt_s = 0.1;
  Propagate(vo, NoiseFree(), rng, &p);
  EXPECT_NEAR(p.pose.x(), 1.0 + 0.1 * std::cos(0.5) - 0.02 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(p.pose.y(), 2.0 + 0.1 * std::sin(0.5) + 0.02 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.pose.z(), 0.55, 1e-12);
  EXPECT_NEAR(p.velocity.x(), (0.1 * std::cos(0.5) - 0.02 * std::sin(0.5)) / 0.1, 1e-12);
  EXPECT_NEAR(p.velocity.z(), 0.5, 1e-12);
}

// Eq. 8: on a VO failure the previous rates carry on (constant velocity), plus the failure noise.
TEST(P10ParticleFilter, VoFailureKeepsTheVelocity) {
  Rng rng(1);
  Particle p;
  p.pose = Eigen::Vector3d(0.0, 0.0, 0.0);
  p.velocity = Eigen::Vector3d(0.5, -0.2, 0.1);
  VoStep lost;
  lost.valid = false;
  lost.v_m = 9.0;  // ignored on a failure
  lost.dt_s = 0.1;
  Propagate(lost, NoiseFree(), rng, &p);
  EXPECT_NEAR(p.pose.x(), 0.05, 1e-12);
  EXPECT_NEAR(p.pose.y(), -0.02, 1e-12);
  EXPECT_NEAR(p.pose.z(), 0.01, 1e-12);
  EXPECT_EQ(p.velocity, Eigen::Vector3d(0.5, -0.2, 0.1));
  // With the failure noise only, the rates spread by sqrt(0.001) per step (sample std over draws).
  MotionParams m = NoiseFree();
  m.sigma2_xdot_failure = 0.001;
  double sum = 0, sum_sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    Particle q;
    Propagate(lost, m, rng, &q);
    sum += q.velocity.x();
    sum_sq += q.velocity.x() * q.velocity.x();
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n - (sum / n) * (sum / n)), std::sqrt(0.001), 0.001);
}

TEST(P10ParticleFilter, ResidualResamplingKeepsTheFloorCopies) {
  Rng rng(3);
  const std::vector<double> w = {0.5, 0.3, 0.15, 0.05};  // N w = 2, 1.2, 0.6, 0.2
  const std::vector<size_t> pick = ResidualResample(w, rng);
  ASSERT_EQ(pick.size(), 4u);
  EXPECT_EQ(pick[0], 0u);
  EXPECT_EQ(pick[1], 0u);
  EXPECT_EQ(pick[2], 1u);
  // The one residual draw takes 1, 2 or 3 (residuals 0.2, 0.6, 0.2; particle 0 has none).
  EXPECT_NE(pick[3], 0u);
  EXPECT_NEAR(EffectiveSampleSize(w), 1.0 / (0.25 + 0.09 + 0.0225 + 0.0025), 1e-12);
  const std::vector<double> uniform(10, 0.1);
  std::vector<size_t> all = ResidualResample(uniform, rng);
  for (size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i], i) << "equal weights: every particle once";
}

}  // namespace
}  // namespace perceptbench::p10
