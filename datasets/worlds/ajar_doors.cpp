#include "datasets/worlds/ajar_doors.h"

#include <cmath>
#include <string>

#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::worlds {

Result<DoorLeaf> MakeDoorLeaf(const Building& building, int door, double ajar_deg) {
  if (door < 0 || size_t(door) >= building.doors.size()) {
    return InvalidInput("door: index " + std::to_string(door) + " out of range (" +
                        std::to_string(building.doors.size()) + " doors)");
  }
  if (!(ajar_deg >= 0.0 && ajar_deg <= 90.0)) return InvalidInput("ajar_deg: expected 0-90, got " + std::to_string(ajar_deg));
  const Door& d = building.doors[size_t(door)];
  const Eigen::Vector2d n = d.normal.normalized();
  const Eigen::Vector2d along(-n.y(), n.x());  // the wall's direction, n turned +90 degrees
  const double a = ajar_deg * 3.14159265358979323846 / 180.0;
  // Hinged at the jamb at -along; the free edge swings from +along towards +n (room_b).
  const Eigen::Vector2d leaf_dir = std::cos(a) * along + std::sin(a) * n;
  DoorLeaf leaf;
  leaf.door = door;
  leaf.ajar_deg = ajar_deg;
  leaf.size = Eigen::Vector3d(d.width_m, kDoorLeafThicknessM, d.height_m);
  leaf.hinge = d.centre - along * (d.width_m / 2);
  const Eigen::Vector2d centre = leaf.hinge + leaf_dir * (d.width_m / 2);
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(leaf_dir.x(), leaf_dir.y(), 0.0);
  R.col(2) = Eigen::Vector3d::UnitZ();
  R.col(1) = R.col(2).cross(R.col(0));
  leaf.T_world_leaf.linear() = R;
  leaf.T_world_leaf.translation() = Eigen::Vector3d(centre.x(), centre.y(), building.FloorZ(d.floor) + d.height_m / 2);
  return leaf;
}

Mesh DoorLeafMesh(const DoorLeaf& leaf) {
  Mesh m = procedural::MakeBox(leaf.size.x(), leaf.size.y(), leaf.size.z());
  procedural::SetUniformColor(m, Eigen::Vector3f(0.92f, 0.92f, 0.90f));
  return m;
}

Result<Bin> MakeBin(const Building& building, int floor, const Eigen::Vector2d& xy, double radius_m, double height_m) {
  if (!(radius_m > 0.0)) return InvalidInput("radius_m: expected > 0");
  if (!(height_m > 0.0)) return InvalidInput("height_m: expected > 0");
  Bin bin;
  bin.radius_m = radius_m;
  bin.height_m = height_m;
  bin.T_world_bin.translation() = Eigen::Vector3d(xy.x(), xy.y(), building.FloorZ(floor) + height_m / 2);
  return bin;
}

Mesh BinMesh(const Bin& bin) {
  Mesh m = procedural::MakeCylinder(bin.radius_m, bin.height_m, 64);
  procedural::SetUniformColor(m, Eigen::Vector3f(0.45f, 0.47f, 0.50f));
  return m;
}

}  // namespace perceptbench::worlds
