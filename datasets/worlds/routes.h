// Sensor trajectories through a building (issue 14, "Trajectories"): a route through rooms and their
// doors, planned on the furnished occupancy grid with a robot's clearance, smoothed, timed at a speed
// and a sensor rate, with the sensor at a height and pitch; optionally looping (laps that revisit the
// same places, each lap with its own lateral offset, heading offset and lighting), across floors
// by the stairs, and hand-held (6-DOF sway and shake on top of the walk).
//
// Frames: T_world_sensor with the camera convention (x right, y down, z forward), world z up.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/rendered_view.h"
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
  // Revisits (paper p11's place recognition under viewpoint and lighting change): lap k's path runs
  // k * lap_lateral_offset_m to the left of lap 0's (reached over the lap's first metre), less where the
  // place leaves no room for it (doors, stairs: every lap keeps clearance_m); lap k's
  // camera looks k * lap_heading_offset_deg to the left of the travel direction (turning at
  // max_yaw_rate_deg_s at the lap's start). No paper gives these; 0 = every lap the same.
  double lap_lateral_offset_m = 0.0;
  double lap_heading_offset_deg = 0.0;
  // One lighting per lap (size laps), recorded per pose for the sequence renderer; empty = the
  // renderer's default lighting on every lap.
  std::vector<LightingParams> lap_lighting;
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
    f("lap_lateral_offset_m", lap_lateral_offset_m);
    f("lap_heading_offset_deg", lap_heading_offset_deg);
    f("lap_lighting", lap_lighting);
  }
};

/// A timed route with what a sequence renderer needs per pose besides the pose.
struct Route {
  Trajectory trajectory;
  std::vector<int> lap;                   // per pose, 0-based
  std::vector<int> floor;                 // per pose: the floor whose level is nearest the feet
  std::vector<LightingParams> lighting;   // per pose: the lap's lighting (defaults when none is given)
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

/// The route through `rooms` (ids on any floors, visited in order; the same timing, heading and
/// hand-held motion as MakeRouteTrajectory, which is this route's trajectory when every room is on one
/// floor). Between rooms on different floors it takes the stairs, one flight per floor: on the landing
/// in front of the first step, straight up the flight's centre line (the feet rise linearly from the
/// first step's front edge to the top step, the sensor at sensor_height_m above them), then sideways
/// off the flight onto the upper floor (down: the same in reverse). Errors as MakeRouteTrajectory's,
/// plus a pose inside a wall or stair piece (a flight without headroom, named by its floors).
Result<Route> MakeRoute(const Building& building, const std::vector<int>& rooms, const RouteParams& params,
                        uint64_t stream_seed);

/// Writes the per-pose lighting next to a TUM trajectory: a "# timestamp lap floor dx dy dz intensity
/// r g b ambient" header, then one line per pose (shortest round-trip numbers), atomically.
Status WriteRouteLighting(const Route& route, const std::string& path);
/// Reads such a file into `route` (lap, floor, lighting; timestamps must equal the trajectory's, which
/// is read separately). Errors name the file and line.
Status ReadRouteLighting(const std::string& path, Route* route);

}  // namespace perceptbench::worlds
