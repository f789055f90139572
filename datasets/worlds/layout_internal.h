// Internal to datasets/worlds: the 2D grid layout (rooms, wall edges with openings, slabs) and the
// structure built from it (planar quads and solid pieces). Not a public API.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "datasets/core/rng.h"
#include "datasets/worlds/building.h"

namespace perceptbench::worlds::internal {

/// An opening in a wall edge: [s0, s1] metres along the edge from its start, [z0, z1] above the floor.
struct Opening {
  SurfaceLabel label = SurfaceLabel::kDoor;  // kDoor or kWindow
  double s0 = 0.0, s1 = 0.0;
  double z0 = 0.0, z1 = 0.0;
};

/// A wall on a cell boundary, layout frame: from `a` to `b` (along u or along v), on its centre line.
struct WallEdge {
  int floor = 0;
  bool along_u = true;  // true: constant v (corridor direction); false: constant u (cross wall)
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  int room_a = -1, room_b = -1;  // room at lower v (along_u) or lower u (cross wall); -1 = outside
  std::vector<Opening> openings;  // at most one: a door (between rooms) or a window (outside)
  double Length() const { return (b - a).norm(); }
};

/// A floor or ceiling rectangle of a room, layout frame.
struct Slab {
  int room = -1;
  bool ceiling = false;
  Eigen::AlignedBox2d rect;
};

struct Layout {
  std::vector<WallEdge> edges;
  std::vector<Slab> slabs;
  std::vector<Eigen::AlignedBox3d> steps;  // stair steps, layout frame with world z
  std::vector<int> step_floor;             // the lower floor of each step
};

/// Rooms, doors, windows, stairs and connections into `building` (which holds params, seed and
/// shear), and the wall edges and slabs they need. Draws from `rng` only.
Layout MakeLayout(Building* building, Rng& rng);

/// Quads (Building::surfaces) and solid pieces (Building::solids) of walls, slabs and stairs.
void BuildStructure(const Layout& layout, Building* building);

/// Furniture and objects (Building::objects, Building::models). Errors: a CAD model that cannot be
/// built or a placement failure other than "no room" (named).
Status Furnish(Building* building);

/// The six quads of a layout-frame box (world z), sheared to world, outward normals.
std::vector<Surface> BoxQuads(const Building& b, const Eigen::AlignedBox3d& box, SurfaceLabel label, int floor);

}  // namespace perceptbench::worlds::internal
