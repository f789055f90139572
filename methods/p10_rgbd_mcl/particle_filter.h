// The particle filter of p10 (Fallon and Leonard 2012, Sec. III-B and III-C): the reduced state
// (x, y, yaw and their rates, Eq. 2), propagation with visual odometry (Eqs. 3-7) or, when it fails,
// a constant-velocity random walk (Eq. 8), and residual resampling on a low effective sample size.
//
// World xy in metres, yaw about +z in radians wrapped to (-pi, pi]; rates in m/s and rad/s (world
// frame); every sigma^2 is a variance per filter step (the paper's dT = 0.1 s).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "datasets/core/rng.h"
#include "datasets/core/status.h"

namespace perceptbench::p10 {

struct MotionParams {
  double sigma2_x = 0.004;       // Eq. 3, m^2 (x and y)
  double sigma2_xdot = 0.0004;   // Eq. 4, (m/s)^2 (x and y rates)
  double sigma2_xdot_failure = 0.001;  // Eq. 8, (m/s)^2
  // The paper gives no yaw noise: the literal reading applies its x values to yaw in the yaw's
  // units ("the same form applies"), rad^2 and (rad/s)^2.
  double sigma2_yaw = 0.004;
  double sigma2_yawdot = 0.0004;
  double sigma2_yawdot_failure = 0.001;

  Status Validate() const;  // every variance >= 0 (0: that noise off)
  template <class F>
  void VisitFields(F&& f) {
    f("sigma2_x", sigma2_x);
    f("sigma2_xdot", sigma2_xdot);
    f("sigma2_xdot_failure", sigma2_xdot_failure);
    f("sigma2_yaw", sigma2_yaw);
    f("sigma2_yawdot", sigma2_yawdot);
    f("sigma2_yawdot_failure", sigma2_yawdot_failure);
  }
};

struct Particle {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();      // (x m, y m, yaw rad)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // (xdot m/s, ydot m/s, yawdot rad/s), world
};

/// One step of visual odometry: the relative motion in the previous base frame (Eq. 5's
/// [v, w, yaw]: forward m, lateral m, turn rad) over dt_s, or a failure (Eq. 8 then).
struct VoStep {
  bool valid = true;
  double v_m = 0.0, w_m = 0.0, yaw_rad = 0.0;
  double dt_s = 0.1;
};

/// Eqs. 3-8 on one particle: the VO rates rotated by the particle's previous yaw (Eqs. 5-7) plus
/// N(0, sigma2_xdot) (Eq. 4), or the previous rates plus N(0, sigma2_xdot_failure) on a failure
/// (Eq. 8); then pose += dt * rate + N(0, sigma2_x) (Eq. 3). REQUIRES: step.dt_s > 0.
void Propagate(const VoStep& step, const MotionParams& params, Rng& rng, Particle* particle);

/// 1 / sum w^2 of normalised weights.
double EffectiveSampleSize(const std::vector<double>& weights);

/// Residual resampling (Liu and Chen 1998): floor(N w_i) copies of particle i, then the remaining
/// R = N - sum floor(N w_i) drawn with probabilities (N w_i - floor(N w_i)) / R. Returns the chosen
/// indices (deterministic copies first, ascending). REQUIRES: weights normalised, non-empty.
std::vector<size_t> ResidualResample(const std::vector<double>& weights, Rng& rng);

}  // namespace perceptbench::p10
