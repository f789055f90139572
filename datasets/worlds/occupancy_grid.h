// 2D occupancy grid of one floor, as ROS nav_msgs/OccupancyGrid holds it and map_server reads and
// writes it (PGM image + YAML: image, mode, resolution, origin, negate, occupied_thresh, free_thresh).
//
// Frame: world xy, metres; cell (ix, iy) covers [origin + (ix, iy) * res, origin + (ix + 1, iy + 1) * res);
// row iy = 0 is the lowest y (ROS order); the PGM's first image row is the highest y (map_server).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/worlds/building.h"

namespace perceptbench::worlds {

struct OccupancyGridOptions {
  double resolution_m = 0.05;   // metres per cell (map_server's common 5 cm)
  double z_min_m = 0.1;         // obstacles are solids meeting this height band above the floor,
  double z_max_m = 2.0;         // metres: door openings (to door_height_m) are free, window sills are not
  bool include_furniture = false;  // false: walls and stairs only (the planes-only map); true: furniture
                                   // footprints too
  double margin_m = 0.5;        // unknown border around the building's footprint
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("resolution_m", resolution_m);
    f("z_min_m", z_min_m);
    f("z_max_m", z_max_m);
    f("include_furniture", include_furniture);
    f("margin_m", margin_m);
  }
};

struct OccupancyGrid {
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;
  static constexpr int8_t kUnknown = -1;

  int floor = 0;
  double resolution_m = 0.05;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world xy of cell (0, 0)'s lower-left corner
  int width = 0, height = 0;
  std::vector<int8_t> cells;  // row-major from row 0 (lowest y): kFree, kOccupied or kUnknown

  int8_t at(int ix, int iy) const { return cells[static_cast<size_t>(iy) * width + ix]; }
  int8_t& at(int ix, int iy) { return cells[static_cast<size_t>(iy) * width + ix]; }
  Eigen::Vector2d CellCentre(int ix, int iy) const {
    return origin + resolution_m * Eigen::Vector2d(ix + 0.5, iy + 0.5);
  }
  /// The cell holding world `xy`; false when outside the grid.
  bool CellOf(const Eigen::Vector2d& xy, int* ix, int* iy) const;
};

/// Rasterises floor `floor`: a cell is occupied when its centre is inside a wall or stair piece of
/// the floor that meets the height band (or a furniture footprint, if asked) or over an opening in
/// the floor slab (a stairwell's flight seen from above); free when over the floor; unknown outside.
OccupancyGrid MakeOccupancyGrid(const Building& building, int floor, const OccupancyGridOptions& options = {});

/// Writes `<dir>/<stem>.pgm` (binary P5: 0 occupied, 254 free, 205 unknown) and `<dir>/<stem>.yaml`
/// (image: <stem>.pgm, mode: trinary, negate: 0, occupied_thresh: 0.65, free_thresh: 0.196), atomically.
Status WriteMapServer(const OccupancyGrid& grid, const std::string& dir, const std::string& stem);

/// Reads a map_server YAML and its image (binary PGM, 8 bit) with map_server's trinary rule:
/// p = (255 - value) / 255 (value / 255 with negate: 1), occupied when p > occupied_thresh, free when
/// p < free_thresh, else unknown. Errors name the file and the key.
Result<OccupancyGrid> ReadMapServer(const std::string& yaml_path);

}  // namespace perceptbench::worlds
