#include "datasets/trajectories/odometry_model.h"

#include <cmath>
#include <random>

#include "datasets/core/param_checks.h"

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

// sample(b): zero-mean normal with variance b (Table 5.4's sample_normal_distribution).
double SampleVariance(double variance, Rng& rng) {
  if (!(variance > 0)) return 0.0;
  return std::normal_distribution<double>(0.0, std::sqrt(variance))(rng);
}

}  // namespace

double WrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

Status OdometryNoiseParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("alpha1", alpha1, 0.0, 100.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("alpha2", alpha2, 0.0, 100.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("alpha3", alpha3, 0.0, 100.0));
  return params::RequireInRange("alpha4", alpha4, 0.0, 100.0);
}

OdometryDeltas OdometryDeltasOf(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  OdometryDeltas d;
  d.trans = std::hypot(b.x() - a.x(), b.y() - a.y());
  d.rot1 = d.trans < 1e-9 ? 0.0 : WrapAngle(std::atan2(b.y() - a.y(), b.x() - a.x()) - a.z());
  d.rot2 = WrapAngle(b.z() - a.z() - d.rot1);
  return d;
}

Eigen::Vector3d SampleMotionModelOdometry(const Eigen::Vector3d& odom_prev, const Eigen::Vector3d& odom_now,
                                          const Eigen::Vector3d& x, const OdometryNoiseParams& a, Rng& rng) {
  const OdometryDeltas d = OdometryDeltasOf(odom_prev, odom_now);
  const double r1 = d.rot1 * d.rot1, t2 = d.trans * d.trans, r2 = d.rot2 * d.rot2;
  const double rot1 = d.rot1 - SampleVariance(a.alpha1 * r1 + a.alpha2 * t2, rng);
  const double trans = d.trans - SampleVariance(a.alpha3 * t2 + a.alpha4 * r1 + a.alpha4 * r2, rng);
  const double rot2 = d.rot2 - SampleVariance(a.alpha1 * r2 + a.alpha2 * t2, rng);
  return {x.x() + trans * std::cos(x.z() + rot1), x.y() + trans * std::sin(x.z() + rot1), WrapAngle(x.z() + rot1 + rot2)};
}

Eigen::Vector3d PlanarPose(const Pose& T, bool forward_is_z) {
  const Eigen::Vector3d f = T.linear().col(forward_is_z ? 2 : 0);
  return {T.translation().x(), T.translation().y(), std::atan2(f.y(), f.x())};
}

Trajectory SimulateOdometry(const Trajectory& gt, const OdometryNoiseParams& alphas, uint64_t stream_seed,
                            bool forward_is_z) {
  PB_CHECK(alphas.Validate().ok()) << alphas.Validate().message();
  Rng rng(stream_seed);
  Trajectory out;
  Eigen::Vector3d reading = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < gt.size(); ++k) {
    const Eigen::Vector3d now = PlanarPose(gt[k].pose(), forward_is_z);
    reading = k == 0 ? now : SampleMotionModelOdometry(PlanarPose(gt[k - 1].pose(), forward_is_z), now, reading, alphas, rng);
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(reading.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(reading.x(), reading.y(), 0.0);
    out.push_back(StampedPose::FromPose(gt[k].timestamp_s, T));
  }
  return out;
}

}  // namespace perceptbench
