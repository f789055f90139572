// Procedural, seeded indoor buildings (issue 14, "Buildings"): floors laid out on a grid as a
// corridor with rooms on both sides, door openings, windows, a stairwell joining each floor to the
// next, planar wall / floor / ceiling quads with a semantic label each, and furniture from box parts
// carrying objects of the procedural CAD library, placed with the table-top scene composer.
//
// Frames: world, metres, z up; floor k's floor surface at z = k * floor_height_m. The layout frame
// (u along the corridor, v across) maps to world by x = u + v * cot(cross_wall_angle_deg), y = v,
// z = z (a shear: corridor walls stay along x, cross walls tilt; 90 degrees = identity).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/worlds/building_params.h"

namespace perceptbench::worlds {

/// Semantic label of a structural surface; stable snake_case names.
enum class SurfaceLabel { kWall, kFloor, kCeiling, kDoor, kWindow, kStairs };
inline std::vector<std::pair<SurfaceLabel, const char*>> EnumNames(SurfaceLabel) {
  return {{SurfaceLabel::kWall, "wall"},   {SurfaceLabel::kFloor, "floor"}, {SurfaceLabel::kCeiling, "ceiling"},
          {SurfaceLabel::kDoor, "door"},   {SurfaceLabel::kWindow, "window"}, {SurfaceLabel::kStairs, "stairs"}};
}
std::string SurfaceLabelName(SurfaceLabel label);

/// A planar convex quad of the structure (corners counter-clockwise seen from the side it faces).
/// Wall pieces are boxes of six quads; "door" is the lintel over a door opening, "window" the sill
/// and head pieces of a window opening.
struct Surface {
  SurfaceLabel label = SurfaceLabel::kWall;
  int floor = 0;
  int room = -1;  // the room whose floor / ceiling this is; -1 for walls and stairs
  std::array<Eigen::Vector3d, 4> corners;  // world, metres
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, outward (towards the free side)
};

/// A solid wall or stair piece as an axis-aligned box in the layout frame (u, v, z world): a world
/// point p is inside when (u, v, z) = Unshear(p) is in `box`. Used for occupancy and collision.
struct SolidPiece {
  SurfaceLabel label = SurfaceLabel::kWall;
  int floor = 0;
  Eigen::AlignedBox3d box;
};

struct Room {
  int id = 0;  // index in Building::rooms (floor-major)
  int floor = 0;
  RoomType type = RoomType::kOffice;
  std::string name;                 // "f<floor>_<type>_<id>", e.g. "f1_office_12"
  Eigen::AlignedBox2d uv;           // layout frame, wall centre lines, metres
  std::array<Eigen::Vector2d, 4> polygon;  // world xy corners (counter-clockwise), wall centre lines
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world xy
};

/// A door opening between two rooms (or a room and the outside, room_b = -1).
struct Door {
  int id = 0;
  int floor = 0;
  int room_a = -1, room_b = -1;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world xy on the wall centre line
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY(); // unit world xy, across the wall from room_a to room_b
  double width_m = 0.0, height_m = 0.0;
};

struct Window {
  int id = 0;
  int floor = 0;
  int room = -1;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world xy on the wall centre line
  double width_m = 0.0, sill_m = 0.0, height_m = 0.0;  // sill above the floor
};

/// A straight flight from `room_lower` (floor f) to `room_upper` (floor f + 1).
struct Stair {
  int id = 0;
  int floor_lower = 0;
  int room_lower = -1, room_upper = -1;
  Eigen::Vector3d bottom = Eigen::Vector3d::Zero();  // world, centre of the first step's front edge
  Eigen::Vector3d top = Eigen::Vector3d::Zero();     // world, centre of the arrival edge
  int steps = 0;
  double width_m = 0.0;
};

/// An edge of the room connectivity graph.
struct Connection {
  int room_a = -1, room_b = -1;
  bool stairs = false;  // false: door `via`; true: stair `via`
  int via = -1;
};

/// Furniture (label table / desk / shelf / counter) or an object on it (label = its CAD class).
struct WorldObject {
  std::string id;        // "obj_0003", unique in the building
  std::string model_id;  // key into Building::models
  std::string label;
  int floor = 0;
  int room = -1;
  int support = -1;      // index into Building::objects of the furniture it rests on; -1 = the floor
  Pose T_world_obj = Pose::Identity();
};

struct Building {
  BuildingParams params;
  uint64_t seed = 0;
  double shear = 0.0;  // cot(cross_wall_angle_deg): world x = u + shear * v
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<Window> windows;
  std::vector<Stair> stairs;
  std::vector<Connection> connections;
  std::vector<Surface> surfaces;
  std::vector<SolidPiece> solids;  // walls and stair steps
  std::vector<WorldObject> objects;
  std::map<std::string, CadModel> models;  // every model an object uses

  double FloorZ(int floor) const { return floor * params.floor_height_m; }
  Eigen::Vector3d Shear(const Eigen::Vector3d& uvz) const {
    return {uvz.x() + shear * uvz.y(), uvz.y(), uvz.z()};
  }
  Eigen::Vector3d Unshear(const Eigen::Vector3d& p) const { return {p.x() - shear * p.y(), p.y(), p.z()}; }
  /// The room whose floor area (inside its wall centre lines) holds world point `xy` on `floor`, or -1.
  int RoomAt(int floor, const Eigen::Vector2d& xy) const;
};

/// Generates a building. Deterministic for (params, seed). Errors: params that cannot be laid out
/// (the message starts with the key); a failure to build a CAD model (named).
Result<Building> GenerateBuilding(const BuildingParams& params, uint64_t seed);

}  // namespace perceptbench::worlds
