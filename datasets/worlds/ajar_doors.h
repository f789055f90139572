// Door leaves standing ajar in a building's door openings, and upright bins (issue 21, p05's text
// claims: "open doors, or slightly open doors ... are not yet segmented as long they are not closed or
// aligned to one other major axis", doors ajar 5-60 degrees; "round objects ... seem to be aligned with
// to at least two geometries according to their normal vectors"). Both are extra meshes with a world
// pose, made to be drawn into a sequence's frames as RenderedSequence's FrameObject (no experiment
// draws them yet; the building's own mesh has open door openings and no bins).
#pragma once

#include <Eigen/Core>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/worlds/building.h"

namespace perceptbench::worlds {

/// A door leaf: a slab of the opening's width and height, hinged at one jamb of door `door` and turned
/// `ajar_deg` about the vertical out of the wall plane towards room_b (0 = closed, flush with the
/// wall's centre line).
struct DoorLeaf {
  int door = -1;                  // index into Building::doors
  double ajar_deg = 0.0;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // width (along the leaf), thickness, height; metres
  Pose T_world_leaf = Pose::Identity();  // the slab's centre; x along the leaf, y its normal, z up
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();  // world xy of the hinge axis
};

/// Door leaf thickness: 4 cm, an interior door's (no paper gives it).
constexpr double kDoorLeafThicknessM = 0.04;

/// The leaf of door `door` at `ajar_deg` in [0, 90]. Errors: a door index out of range, an angle
/// outside [0, 90].
Result<DoorLeaf> MakeDoorLeaf(const Building& building, int door, double ajar_deg);
/// Its mesh in the leaf frame (the pose is T_world_leaf), painted white.
Mesh DoorLeafMesh(const DoorLeaf& leaf);

/// An upright round bin standing on a floor.
struct Bin {
  double radius_m = 0.0, height_m = 0.0;
  Pose T_world_bin = Pose::Identity();  // the cylinder's centre, axis along world z
};
/// A bin of `radius_m` x `height_m` standing on floor `floor` at world xy `xy`. Errors: sizes <= 0.
Result<Bin> MakeBin(const Building& building, int floor, const Eigen::Vector2d& xy, double radius_m, double height_m);
/// Its mesh in the bin frame: a closed cylinder of 64 segments (the faceting stays under 3 degrees of
/// normal, below the scorers' 5-degree threshold), painted grey.
Mesh BinMesh(const Bin& bin);

}  // namespace perceptbench::worlds
