#include "datasets/search_worlds/search_world.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"

namespace perceptbench::search_worlds {
namespace {

using worlds::OccupancyGrid;

// Marks the cells whose centres lie in [x0, x1] x [y0, y1] (metres) as `value`.
void Fill(OccupancyGrid* grid, double x0, double y0, double x1, double y1, int8_t value) {
  for (int iy = 0; iy < grid->height; ++iy) {
    for (int ix = 0; ix < grid->width; ++ix) {
      const Eigen::Vector2d c = grid->CellCentre(ix, iy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) grid->at(ix, iy) = value;
    }
  }
}

// Outer walls, interior walls between the rooms_x x rooms_y rooms with one door gap per segment, and
// random obstacles kept 1 m clear of the start.
OccupancyGrid MakeGrid(const SearchWorldParams& p, Rng& rng) {
  OccupancyGrid grid;
  grid.resolution_m = p.resolution_m;
  grid.width = static_cast<int>(std::lround(p.width_m / p.resolution_m));
  grid.height = static_cast<int>(std::lround(p.height_m / p.resolution_m));
  grid.cells.assign(static_cast<size_t>(grid.width) * grid.height, OccupancyGrid::kFree);
  const double t = p.wall_thickness_m, w = p.width_m, h = p.height_m;
  Fill(&grid, 0, 0, w, t, OccupancyGrid::kOccupied);
  Fill(&grid, 0, h - t, w, h, OccupancyGrid::kOccupied);
  Fill(&grid, 0, 0, t, h, OccupancyGrid::kOccupied);
  Fill(&grid, w - t, 0, w, h, OccupancyGrid::kOccupied);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double room_w = w / p.rooms_x, room_h = h / p.rooms_y;
  for (int i = 1; i < p.rooms_x; ++i) {  // vertical walls at x = i room_w, one door per room row
    const double x = i * room_w;
    for (int j = 0; j < p.rooms_y; ++j) {
      const double y0 = j * room_h, y1 = y0 + room_h;
      const double door = y0 + t + p.door_width_m / 2 + unit(rng) * (room_h - 2 * t - p.door_width_m);
      Fill(&grid, x - t / 2, y0, x + t / 2, door - p.door_width_m / 2, OccupancyGrid::kOccupied);
      Fill(&grid, x - t / 2, door + p.door_width_m / 2, x + t / 2, y1, OccupancyGrid::kOccupied);
    }
  }
  for (int j = 1; j < p.rooms_y; ++j) {  // horizontal walls at y = j room_h, one door per room column
    const double y = j * room_h;
    for (int i = 0; i < p.rooms_x; ++i) {
      const double x0 = i * room_w, x1 = x0 + room_w;
      const double door = x0 + t + p.door_width_m / 2 + unit(rng) * (room_w - 2 * t - p.door_width_m);
      Fill(&grid, x0, y - t / 2, door - p.door_width_m / 2, y + t / 2, OccupancyGrid::kOccupied);
      Fill(&grid, door + p.door_width_m / 2, y - t / 2, x1, y + t / 2, OccupancyGrid::kOccupied);
    }
  }
  std::uniform_real_distribution<double> side(p.obstacle_min_m, p.obstacle_max_m);
  for (int k = 0; k < p.num_obstacles; ++k) {
    const double sx = side(rng), sy = side(rng);
    const double x0 = unit(rng) * (w - sx), y0 = unit(rng) * (h - sy);
    const bool near_start = p.start_x_m > x0 - 1 && p.start_x_m < x0 + sx + 1 && p.start_y_m > y0 - 1 &&
                            p.start_y_m < y0 + sy + 1;
    if (!near_start) Fill(&grid, x0, y0, x0 + sx, y0 + sy, OccupancyGrid::kOccupied);
  }
  return grid;
}

bool FreeCell(const OccupancyGrid& grid, const Eigen::Vector2d& xy, int* ix, int* iy) {
  return grid.CellOf(xy, ix, iy) && grid.at(*ix, *iy) == OccupancyGrid::kFree;
}

}  // namespace

Status SearchWorldParams::Validate() const {
  using params::FieldError;
  PB_RETURN_IF_ERROR(params::RequireGreater("width_m", width_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("height_m", height_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("resolution_m", resolution_m, 0.01, 1.0));
  if (num_objects < 1) return FieldError("num_objects", "must be >= 1 (got " + std::to_string(num_objects) + ")");
  if (viewpoints_per_object < 1) {
    return FieldError("viewpoints_per_object", "must be >= 1 (got " + std::to_string(viewpoints_per_object) + ")");
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_object_spacing_m", min_object_spacing_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("viewpoint_min_radius_m", viewpoint_min_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("viewpoint_max_radius_m", viewpoint_max_radius_m, viewpoint_min_radius_m));
  PB_RETURN_IF_ERROR(params::RequireGreater("speed_m_s", speed_m_s, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("recognition_s", recognition_s, 0.0));
  if (rooms_x < 1 || rooms_y < 1) return FieldError(rooms_x < 1 ? "rooms_x" : "rooms_y", "must be >= 1");
  PB_RETURN_IF_ERROR(params::RequireGreater("wall_thickness_m", wall_thickness_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("door_width_m", door_width_m, 0.0));
  if (num_obstacles < 0) return FieldError("num_obstacles", "must be >= 0");
  PB_RETURN_IF_ERROR(params::RequireGreater("obstacle_min_m", obstacle_min_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("obstacle_max_m", obstacle_max_m, obstacle_min_m));
  PB_RETURN_IF_ERROR(params::RequireInRange("start_x_m", start_x_m, 0.0, width_m));
  PB_RETURN_IF_ERROR(params::RequireInRange("start_y_m", start_y_m, 0.0, height_m));
  if (max_tries < 1) return FieldError("max_tries", "must be >= 1");
  return Status::Ok();
}

namespace {

// The grid, the start and the objects of `world` (the first draws of Rng(world->seed)); the
// viewpoints and travel times come after, from the same generator.
Status LayOut(const SearchWorldParams& p, Rng& rng, SearchWorld* world) {
  world->recognition_s = p.recognition_s;
  world->grid = MakeGrid(p, rng);
  world->start = Eigen::Vector2d(p.start_x_m, p.start_y_m);
  int ix = 0, iy = 0;
  if (!FreeCell(world->grid, world->start, &ix, &iy)) return InvalidInput("start_x_m: the start is not on a free cell");
  std::uniform_real_distribution<double> ux(0.0, p.width_m), uy(0.0, p.height_m);
  for (int o = 0; o < p.num_objects; ++o) {
    bool placed = false;
    for (int tr = 0; tr < p.max_tries && !placed; ++tr) {
      const Eigen::Vector2d c(ux(rng), uy(rng));
      if (!FreeCell(world->grid, c, &ix, &iy)) continue;
      placed = true;
      for (const Eigen::Vector2d& other : world->objects) placed = placed && (c - other).norm() >= p.min_object_spacing_m;
      if (placed) world->objects.push_back(c);
    }
    if (!placed) {
      return InvalidInput("min_object_spacing_m: cannot place " + std::to_string(p.num_objects) + " objects " +
                          params::FormatNumber(p.min_object_spacing_m) + " m apart on the free cells (world seed " +
                          std::to_string(world->seed) + ")");
    }
  }
  return Status::Ok();
}

}  // namespace

Status CheckSearchWorldLayout(const SearchWorldParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  Rng rng(seed);
  SearchWorld world;
  world.seed = seed;
  return LayOut(params, rng, &world);
}

Result<SearchWorld> MakeSearchWorld(const SearchWorldParams& p, uint64_t seed) {
  PB_RETURN_IF_ERROR(p.Validate());
  Rng rng(seed);
  SearchWorld world;
  world.seed = seed;
  PB_RETURN_IF_ERROR(LayOut(p, rng, &world));
  int ix = 0, iy = 0;
  FreeCell(world.grid, world.start, &ix, &iy);
  const std::vector<double> from_start = GridDistances(world.grid, ix, iy);
  std::uniform_real_distribution<double> radius(p.viewpoint_min_radius_m, p.viewpoint_max_radius_m);
  std::uniform_real_distribution<double> bearing(0.0, 2.0 * M_PI);
  for (int o = 0; o < p.num_objects; ++o) {
    for (int j = 0; j < p.viewpoints_per_object; ++j) {
      for (int tr = 0; tr < p.max_tries; ++tr) {
        const double r = radius(rng), b = bearing(rng);
        const Eigen::Vector2d v = world.objects[o] + r * Eigen::Vector2d(std::cos(b), std::sin(b));
        if (!FreeCell(world.grid, v, &ix, &iy) || !std::isfinite(from_start[iy * world.grid.width + ix])) continue;
        world.viewpoints.push_back(v);
        world.viewpoint_object.push_back(o);
        break;
      }
    }
    if (world.viewpoint_object.empty() || world.viewpoint_object.back() != o) {
      return Unavailable("world seed " + std::to_string(seed) + ": object " + std::to_string(o) +
                         " has no free viewpoint reachable from the start");
    }
  }
  std::vector<Eigen::Vector2d> locations{world.start};
  locations.insert(locations.end(), world.viewpoints.begin(), world.viewpoints.end());
  world.travel_s = GridTravelTimes(world.grid, locations, p.speed_m_s);
  return world;
}

}  // namespace perceptbench::search_worlds
