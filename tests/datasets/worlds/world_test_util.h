// Buildings shared by the worlds tests (generated once per process).
#pragma once

#include <gtest/gtest.h>

#include "datasets/worlds/building.h"

namespace perceptbench::worlds::testing {

/// The default building (2 floors, Manhattan), seed 7.
inline const Building& DefaultBuilding() {
  static const Building b = GenerateBuilding(BuildingParams{}, 7).value();
  return b;
}

/// Three floors, cross walls at 70 degrees to the corridor, seed 11.
inline const Building& ShearedBuilding() {
  static const Building b = [] {
    BuildingParams p;
    p.num_floors = 3;
    p.cells_x = 5;
    p.cells_y = 5;
    p.cross_wall_angle_deg = 70.0;
    return GenerateBuilding(p, 11).value();
  }();
  return b;
}

/// True when world point p is strictly inside a solid piece of `floor` (shrunk by `eps`).
inline bool InsideSolid(const Building& b, const Eigen::Vector3d& p, double eps = 1e-6) {
  const Eigen::Vector3d q = b.Unshear(p);
  for (const SolidPiece& s : b.solids) {
    if ((q.array() > s.box.min().array() + eps).all() && (q.array() < s.box.max().array() - eps).all()) return true;
  }
  return false;
}

}  // namespace perceptbench::worlds::testing
