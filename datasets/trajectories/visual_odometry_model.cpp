#include "datasets/trajectories/visual_odometry_model.h"

#include <cmath>
#include <random>
#include <string>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"
#include "datasets/trajectories/odometry_model.h"

namespace perceptbench {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

bool InOutage(const std::vector<VoOutage>& outages, double t) {
  for (const VoOutage& o : outages) {
    if (t >= o.start_s && t < o.end_s) return true;
  }
  return false;
}

Pose PlanarToPose(const Eigen::Vector3d& xytheta, double z) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(xytheta.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(xytheta.x(), xytheta.y(), z);
  return T;
}

}  // namespace

Status VisualOdometryNoiseParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireAtLeast("mean_velocity_error_mps", mean_velocity_error_mps, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("yaw_rate_sigma_radps", yaw_rate_sigma_radps, 0.0));
  for (size_t i = 0; i < outages.size(); ++i) {
    const std::string key = "outages[" + std::to_string(i) + "]";
    PB_RETURN_IF_ERROR(params::RequireFinite(key + ".start_s", outages[i].start_s));
    PB_RETURN_IF_ERROR(params::RequireFinite(key + ".end_s", outages[i].end_s));
    if (outages[i].end_s < outages[i].start_s) return params::FieldError(key + ".end_s", "must be >= start_s");
  }
  return Status::Ok();
}

VisualOdometryReadings SimulateVisualOdometry(const Trajectory& truth, const VisualOdometryNoiseParams& params,
                                              uint64_t stream_seed) {
  PB_CHECK(params.Validate().ok()) << params.Validate().message();
  VisualOdometryReadings out;
  if (truth.empty()) return out;
  Rng rng(stream_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma_v = params.mean_velocity_error_mps / std::sqrt(kHalfPi);
  const double z = truth.front().translation.z();
  Eigen::Vector3d reading = PlanarPose(truth.front().pose(), /*forward_is_z=*/false);
  out.poses.push_back(StampedPose::FromPose(truth.front().timestamp_s, PlanarToPose(reading, z)));
  out.outage.push_back(InOutage(params.outages, truth.front().timestamp_s));
  for (size_t k = 1; k < truth.size(); ++k) {
    const double dt = truth[k].timestamp_s - truth[k - 1].timestamp_s;
    const Eigen::Vector3d a = PlanarPose(truth[k - 1].pose(), false), b = PlanarPose(truth[k].pose(), false);
    const double c = std::cos(a.z()), s = std::sin(a.z());
    const Eigen::Vector2d d = b.head<2>() - a.head<2>();
    // Relative motion in the previous base frame (forward v, lateral w, turn), then its noise; the
    // draws happen on every step so the outages do not shift the noise of later steps.
    double v = c * d.x() + s * d.y(), w = -s * d.x() + c * d.y(), turn = WrapAngle(b.z() - a.z());
    v += sigma_v * dt * normal(rng);
    w += sigma_v * dt * normal(rng);
    turn += params.yaw_rate_sigma_radps * dt * normal(rng);
    const bool lost = InOutage(params.outages, truth[k].timestamp_s);
    if (!lost) {
      const double rc = std::cos(reading.z()), rs = std::sin(reading.z());
      reading = Eigen::Vector3d(reading.x() + rc * v - rs * w, reading.y() + rs * v + rc * w,
                                WrapAngle(reading.z() + turn));
    }
    out.poses.push_back(StampedPose::FromPose(truth[k].timestamp_s, PlanarToPose(reading, z)));
    out.outage.push_back(lost);
  }
  return out;
}

}  // namespace perceptbench
