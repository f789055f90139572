// Planar scanning laser range finder like a Hokuyo UTM-30LX (270 degrees, 0.25 degree steps, 30 m),
// simulated by ray casting the scene with the CPU BVH (datasets/raycast); the scan has the fields of
// ROS sensor_msgs/LaserScan.
//
// Sensor frame: x forward, y left, z up (ROS), metres; beam i leaves the origin in the xy plane at
// angle angle_min + i * angle_increment, counter-clockwise from +x seen from above.
#pragma once

#include <cstdint>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/laser_scan.h"
#include "datasets/core/status.h"
#include "datasets/raycast/ray_caster.h"

namespace perceptbench {

struct LaserScanParams {
  // Hokuyo UTM-30LX data sheet: 270 degree field of view, 0.25 degree resolution (1081 steps),
  // 0.1 to 30 m, accuracy +-30 mm up to 10 m (+-50 mm beyond); sigma 1 cm is our reading of it.
  double angle_min_deg = -135.0;
  double angle_max_deg = 135.0;
  double angle_increment_deg = 0.25;
  double range_min_m = 0.1;
  double range_max_m = 30.0;
  double range_noise_sigma_m = 0.01;  // metres, 1 sigma, Gaussian, per beam
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("angle_min_deg", angle_min_deg);
    f("angle_max_deg", angle_max_deg);
    f("angle_increment_deg", angle_increment_deg);
    f("range_min_m", range_min_m);
    f("range_max_m", range_max_m);
    f("range_noise_sigma_m", range_noise_sigma_m);
  }
};

/// Beams: round((angle_max - angle_min) / angle_increment) + 1 (1081 for the defaults).
int LaserNumBeams(const LaserScanParams& params);

/// One scan from a sensor at T_world_sensor. The true range is the first hit along the beam; noise
/// N(0, sigma^2) is added from Rng(seed) beam by beam, and a noisy range outside [range_min,
/// range_max] is no return. Errors: bad params (named).
Result<LaserScan> ScanLaser(const RayCaster& scene, const Pose& T_world_sensor, const LaserScanParams& params,
                            uint64_t seed);

}  // namespace perceptbench
