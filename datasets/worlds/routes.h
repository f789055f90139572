// Sensor trajectories through a building (issue 14, "Trajectories"): a route through rooms and their
// doors, planned on the furnished occupancy grid with a robot's clearance, smoothed, timed at a speed
// and a sensor rate, with the sensor at a height and pitch; optionally looping (laps that revisit the
// same places) and hand-held (6-DOF sway and shake on top of the walk).
//
// Frames: T_world_sensor with the camera convention (x right, y down, z forward), world z up.
#pragma once

#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"
#include "datasets/worlds/building.h"

namespace perceptbench::worlds {

struct RouteParams {
  double speed_mps = 0.4;            // a wheeled indoor robot's cruise (TUM's Pioneer runs: 0.2-0.5)
  double sensor_rate_hz = 30.0;      // Kinect v1 frame rate
  double sensor_height_m = 1.0;      // optical centre above the floor
  double sensor_pitch_deg = 0.0;     // optical axis below the horizontal
  double clearance_m = 0.35;         // the path's distance from walls and furniture (a robot's radius)
  double smoothing_m = 1.0;          // moving-average window along the path (rounds the corners)
  double max_yaw_rate_deg_s = 90.0;  // the heading follows the path's tangent at most this fast
  bool loop = false;                 // return to the first room at the end of each lap
  int laps = 1;                      // repetitions of the route (> 1 needs loop)
  bool hand_held = false;            // add sway and shake (6-DOF) to every pose
  double sway_translation_m = 0.05;  // slow body sway: amplitude per axis, metres
  double sway_rotation_deg = 10.0;   // amplitude per axis (roll, pitch, yaw), degrees
  double sway_frequency_hz = 0.3;
  double shake_translation_m = 0.005;  // hand tremor: amplitude per axis, metres
  double shake_rotation_deg = 0.5;
  double shake_frequency_hz = 4.0;
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("speed_mps", speed_mps);
    f("sensor_rate_hz", sensor_rate_hz);
    f("sensor_height_m", sensor_height_m);
    f("sensor_pitch_deg", sensor_pitch_deg);
    f("clearance_m", clearance_m);
    f("smoothing_m", smoothing_m);
    f("max_yaw_rate_deg_s", max_yaw_rate_deg_s);
    f("loop", loop);
    f("laps", laps);
    f("hand_held", hand_held);
    f("sway_translation_m", sway_translation_m);
    f("sway_rotation_deg", sway_rotation_deg);
    f("sway_frequency_hz", sway_frequency_hz);
    f("shake_translation_m", shake_translation_m);
    f("shake_rotation_deg", shake_rotation_deg);
    f("shake_frequency_hz", shake_frequency_hz);
  }
};

/// Every room of `floor` but the stairwell, in id order (the corridor first): a tour of the floor.
std::vector<int> RoomTour(const Building& building, int floor);

/// The smoothed path through `rooms` (ids on `floor`, visited in order; each room's waypoint is its
/// free place farthest from walls and furniture), world xy, resampled every 2 cm.
Result<std::vector<Eigen::Vector2d>> RoutePath(const Building& building, int floor, const std::vector<int>& rooms,
                                               const RouteParams& params);

/// The timed sensor trajectory along RoutePath, starting at time 0, one pose per 1 / sensor_rate_hz,
/// speed_mps along the path before smoothing (so a little slower through the rounded corners); the
/// heading follows the tangent, the camera looks sensor_pitch_deg down, without roll.
/// Hand-held motion draws its phases and frequencies from Rng(stream_seed). Errors: bad params
/// (named), a room not on the floor, or rooms no path with the clearance joins (named).
Result<Trajectory> MakeRouteTrajectory(const Building& building, int floor, const std::vector<int>& rooms,
                                       const RouteParams& params, uint64_t stream_seed);

}  // namespace perceptbench::worlds
