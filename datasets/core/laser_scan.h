// One planar laser scan with the fields of ROS sensor_msgs/LaserScan: the data type shared by the
// simulated scanner (renderers/sensors/laser_scan.h), sequences (datasets/core/sequence.h) and the
// methods that read scans.
//
// Sensor frame: x forward, y left, z up (ROS), metres; beam i leaves the origin in the xy plane at
// angle angle_min_rad + i * angle_increment_rad, counter-clockwise from +x seen from above.
#pragma once

#include <cstddef>
#include <vector>

namespace perceptbench {

struct LaserScan {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<float> ranges;  // per beam; +infinity = no return within [range_min_m, range_max_m] (REP 117)
  double AngleOf(size_t beam) const { return angle_min_rad + beam * angle_increment_rad; }
};

}  // namespace perceptbench
