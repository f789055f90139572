#include "renderers/sensors/laser_scan.h"

#include <cmath>
#include <limits>
#include <random>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"

namespace perceptbench {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

Status LaserScanParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("angle_min_deg", angle_min_deg, -180.0, 180.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("angle_max_deg", angle_max_deg, angle_min_deg, 180.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("angle_increment_deg", angle_increment_deg, 0.001, 360.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("range_min_m", range_min_m, 0.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("range_max_m", range_max_m, range_min_m));
  return params::RequireInRange("range_noise_sigma_m", range_noise_sigma_m, 0.0, 10.0);
}

int LaserNumBeams(const LaserScanParams& p) {
  return static_cast<int>(std::lround((p.angle_max_deg - p.angle_min_deg) / p.angle_increment_deg)) + 1;
}

Result<LaserScan> ScanLaser(const RayCaster& scene, const Pose& T, const LaserScanParams& p, uint64_t seed) {
  PB_RETURN_IF_ERROR(p.Validate());
  LaserScan scan;
  scan.angle_min_rad = p.angle_min_deg * kPi / 180;
  scan.angle_increment_rad = p.angle_increment_deg * kPi / 180;
  scan.range_min_m = p.range_min_m;
  scan.range_max_m = p.range_max_m;
  const int n = LaserNumBeams(p);
  scan.ranges.assign(n, std::numeric_limits<float>::infinity());
  Rng rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Vector3d origin = T.translation();
  for (int i = 0; i < n; ++i) {
    const double a = scan.AngleOf(i);
    const Eigen::Vector3d dir = T.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    const double z = noise(rng);  // drawn for every beam, so beam i's noise does not depend on the others' hits
    const auto hit = scene.Cast(origin, dir, p.range_max_m + 6 * p.range_noise_sigma_m);
    if (!hit) continue;
    const double r = hit->t_m + p.range_noise_sigma_m * z;
    if (r >= p.range_min_m && r <= p.range_max_m) scan.ranges[i] = static_cast<float>(r);
  }
  return scan;
}

}  // namespace perceptbench
