// Simulated worlds for time-limited object search (p09; the paper gives no geometry, so every value
// here is the harness's, issue 23): a 20 x 20 m floor on a 10 cm occupancy grid with rooms (interior
// walls with door gaps) and rectangular obstacles, a fixed start, n candidate objects at least
// min_object_spacing_m apart on free cells, m viewpoints per object at 0.6-1.5 m and random bearings
// on free cells, and travel times along 8-connected grid shortest paths at speed_m_s.
//
// Frame: world xy, metres; the grid's cell (0, 0) has its lower-left corner at the origin.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/worlds/occupancy_grid.h"

namespace perceptbench::search_worlds {

struct SearchWorldParams {
  double width_m = 20.0;         // floor size, metres (issue 23)
  double height_m = 20.0;
  double resolution_m = 0.1;     // grid cell, metres (issue 23: 10 cm)
  int num_objects = 6;           // n >= 1
  int viewpoints_per_object = 3; // m >= 1
  double min_object_spacing_m = 2.0;     // issue 23
  double viewpoint_min_radius_m = 0.6;   // issue 23
  double viewpoint_max_radius_m = 1.5;   // issue 23
  double speed_m_s = 0.5;                // issue 23
  double recognition_s = 5.0;            // t_rec, issue 23
  // Rooms: a rooms_x x rooms_y grid of rooms split by interior walls, one door gap per wall segment
  // between two rooms (a choice: four rooms make the grid paths differ from straight lines).
  int rooms_x = 2;
  int rooms_y = 2;
  double wall_thickness_m = 0.2;  // two cells (a choice: a diagonal step never slips through)
  double door_width_m = 1.0;      // a choice: a common door width
  int num_obstacles = 8;          // random axis-aligned boxes (a choice: furniture-like clutter)
  double obstacle_min_m = 0.4;    // obstacle side range, metres (a choice)
  double obstacle_max_m = 1.6;
  double start_x_m = 1.0;         // the fixed start, metres (a corner room, clear of walls)
  double start_y_m = 1.0;
  int max_tries = 2000;           // draws per object / per viewpoint before giving up

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("width_m", width_m);
    f("height_m", height_m);
    f("resolution_m", resolution_m);
    f("num_objects", num_objects);
    f("viewpoints_per_object", viewpoints_per_object);
    f("min_object_spacing_m", min_object_spacing_m);
    f("viewpoint_min_radius_m", viewpoint_min_radius_m);
    f("viewpoint_max_radius_m", viewpoint_max_radius_m);
    f("speed_m_s", speed_m_s);
    f("recognition_s", recognition_s);
    f("rooms_x", rooms_x);
    f("rooms_y", rooms_y);
    f("wall_thickness_m", wall_thickness_m);
    f("door_width_m", door_width_m);
    f("num_obstacles", num_obstacles);
    f("obstacle_min_m", obstacle_min_m);
    f("obstacle_max_m", obstacle_max_m);
    f("start_x_m", start_x_m);
    f("start_y_m", start_y_m);
    f("max_tries", max_tries);
  }
};

struct SearchWorld {
  uint64_t seed = 0;
  worlds::OccupancyGrid grid;  // kFree / kOccupied cells
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // world xy, metres
  std::vector<Eigen::Vector2d> objects;             // candidate object positions
  std::vector<Eigen::Vector2d> viewpoints;          // all viewpoints, object-major
  std::vector<int> viewpoint_object;                // object index of each viewpoint
  /// (1 + V) x (1 + V) row-major travel times, seconds: location 0 = start, 1 + v = viewpoint v.
  std::vector<double> travel_s;
  double recognition_s = 5.0;
  int num_locations() const { return static_cast<int>(viewpoints.size()) + 1; }
};

/// Makes the world of `seed` (draws from Rng(seed); the caller derives the seed with StreamSeed).
/// Errors: invalid params (InvalidInput naming the key); objects that cannot be placed
/// min_object_spacing_m apart (InvalidInput naming min_object_spacing_m); an object without a free,
/// reachable viewpoint (Unavailable naming the seed and the object).
Result<SearchWorld> MakeSearchWorld(const SearchWorldParams& params, uint64_t seed);

/// The layout part of MakeSearchWorld(params, seed) (grid, start, objects; the same draws), without
/// viewpoints or travel times: a cheap check that the world of `seed` can be laid out. Errors: those
/// of MakeSearchWorld except the viewpoint one.
Status CheckSearchWorldLayout(const SearchWorldParams& params, uint64_t seed);

/// Shortest 8-connected path lengths over free cells from `source` to every cell, metres (infinity
/// where unreachable). Label-setting with a bucket queue (grid_paths.cpp).
std::vector<double> GridDistances(const worlds::OccupancyGrid& grid, int source_ix, int source_iy);

/// Travel-time matrix between `points` (world xy): one GridDistances per point, / speed_m_s.
/// Unreachable pairs are infinity.
std::vector<double> GridTravelTimes(const worlds::OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points,
                                    double speed_m_s);

}  // namespace perceptbench::search_worlds
