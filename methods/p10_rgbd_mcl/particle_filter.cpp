#include "methods/p10_rgbd_mcl/particle_filter.h"

#include <cmath>
#include <random>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/trajectories/odometry_model.h"

namespace perceptbench::p10 {

Status MotionParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireAtLeast("sigma2_x", sigma2_x, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("sigma2_xdot", sigma2_xdot, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("sigma2_xdot_failure", sigma2_xdot_failure, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("sigma2_yaw", sigma2_yaw, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("sigma2_yawdot", sigma2_yawdot, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("sigma2_yawdot_failure", sigma2_yawdot_failure, 0.0));
  return Status::Ok();
}

void Propagate(const VoStep& step, const MotionParams& p, Rng& rng, Particle* particle) {
  PB_CHECK(step.dt_s > 0);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d& x = particle->pose;
  Eigen::Vector3d& rate = particle->velocity;
  if (step.valid) {
    const double c = std::cos(x.z()), s = std::sin(x.z());
    const Eigen::Vector3d vo((step.v_m * c - step.w_m * s) / step.dt_s, (step.v_m * s + step.w_m * c) / step.dt_s,
                             step.yaw_rad / step.dt_s);  // Eqs. 5-7
    const double sx = std::sqrt(p.sigma2_xdot), syaw = std::sqrt(p.sigma2_yawdot);
    rate = vo + Eigen::Vector3d(sx * n(rng), sx * n(rng), syaw * n(rng));  // Eq. 4
  } else {
    const double sx = std::sqrt(p.sigma2_xdot_failure), syaw = std::sqrt(p.sigma2_yawdot_failure);
    rate += Eigen::Vector3d(sx * n(rng), sx * n(rng), syaw * n(rng));  // Eq. 8
  }
  const double sx = std::sqrt(p.sigma2_x), syaw = std::sqrt(p.sigma2_yaw);
  x += step.dt_s * rate + Eigen::Vector3d(sx * n(rng), sx * n(rng), syaw * n(rng));  // Eq. 3
  x.z() = WrapAngle(x.z());
}

double EffectiveSampleSize(const std::vector<double>& w) {
  double sum_sq = 0.0;
  for (double v : w) sum_sq += v * v;
  return sum_sq > 0 ? 1.0 / sum_sq : 0.0;
}

std::vector<size_t> ResidualResample(const std::vector<double>& w, Rng& rng) {
  PB_CHECK(!w.empty());
  const size_t n = w.size();
  std::vector<size_t> out;
  out.reserve(n);
  std::vector<double> residual(n);
  for (size_t i = 0; i < n; ++i) {
    const double nw = double(n) * w[i];
    const size_t copies = size_t(std::floor(nw));
    for (size_t c = 0; c < copies && out.size() < n; ++c) out.push_back(i);
    residual[i] = std::max(0.0, nw - double(copies));
  }
  if (out.size() < n) {
    double total = 0.0;
    for (double r : residual) total += r;
    if (!(total > 0)) residual.assign(n, 1.0);  // rounding left no residual mass: uniform
    std::discrete_distribution<size_t> pick(residual.begin(), residual.end());
    while (out.size() < n) out.push_back(pick(rng));
  }
  return out;
}

}  // namespace perceptbench::p10
