#include "datasets/worlds/building.h"

#include <cmath>

#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "datasets/worlds/layout_internal.h"

namespace perceptbench::worlds {

std::string SurfaceLabelName(SurfaceLabel label) { return params::EnumToString(label); }

int Building::RoomAt(int floor, const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d uv = Unshear(Eigen::Vector3d(xy.x(), xy.y(), 0)).head<2>();
  for (const Room& r : rooms) {
    if (r.floor == floor && r.uv.contains(uv)) return r.id;
  }
  return -1;
}

Result<Building> GenerateBuilding(const BuildingParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  Building b;
  b.params = params;
  b.seed = seed;
  constexpr double kPi = 3.14159265358979323846;
  const double angle = params.cross_wall_angle_deg * kPi / 180.0;
  b.shear = params.IsManhattan() ? 0.0 : std::cos(angle) / std::sin(angle);
  Rng rng(StreamSeed(seed, "building", "worlds_layout"));
  const internal::Layout layout = internal::MakeLayout(&b, rng);
  internal::BuildStructure(layout, &b);
  PB_RETURN_IF_ERROR(internal::Furnish(&b));
  return b;
}

}  // namespace perceptbench::worlds
