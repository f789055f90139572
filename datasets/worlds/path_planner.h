// Shortest paths on an occupancy grid that keep a clearance from every non-free cell (A* over
// 8-connected cells, then line-of-sight shortcuts), for robot routes through a building.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/worlds/occupancy_grid.h"

namespace perceptbench::worlds {

/// Per cell, the distance in metres from its centre to the nearest non-free (occupied or unknown)
/// cell's centre (8-connected chamfer distance: steps of 1 and sqrt(2) cells); 0 on non-free cells.
std::vector<float> ClearanceMap(const OccupancyGrid& grid);

/// A polyline of world xy points from `start` to `goal` whose every point keeps `clearance_m`
/// (checked on the cells it crosses). NotFound when either end lacks the clearance or no such path exists.
Result<std::vector<Eigen::Vector2d>> PlanPath(const OccupancyGrid& grid, const std::vector<float>& clearance,
                                              const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                              double clearance_m);

}  // namespace perceptbench::worlds
