#include "datasets/worlds/occupancy_grid.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "datasets/core/atomic_file.h"
#include "datasets/core/param_checks.h"

namespace perceptbench::worlds {
namespace {

constexpr uint8_t kPgmOccupied = 0, kPgmFree = 254, kPgmUnknown = 205;

// The world xy bounds of a layout-frame rectangle (sheared corners).
Eigen::AlignedBox2d WorldBounds(const Building& b, const Eigen::AlignedBox2d& uv) {
  Eigen::AlignedBox2d out;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d c((i & 1) ? uv.max().x() : uv.min().x(), (i & 2) ? uv.max().y() : uv.min().y(), 0);
    out.extend(b.Shear(c).head<2>());
  }
  return out;
}

// Calls mark(ix, iy) for every cell whose centre is inside the layout-frame rectangle `uv`.
template <class F>
void ForCellsIn(const Building& b, const OccupancyGrid& g, const Eigen::AlignedBox2d& uv, F&& mark) {
  const Eigen::AlignedBox2d w = WorldBounds(b, uv);
  const int x0 = std::max(0, static_cast<int>(std::floor((w.min().x() - g.origin.x()) / g.resolution_m)));
  const int y0 = std::max(0, static_cast<int>(std::floor((w.min().y() - g.origin.y()) / g.resolution_m)));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::ceil((w.max().x() - g.origin.x()) / g.resolution_m)));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::ceil((w.max().y() - g.origin.y()) / g.resolution_m)));
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const Eigen::Vector2d c = g.CellCentre(ix, iy);
      if (uv.contains(b.Unshear(Eigen::Vector3d(c.x(), c.y(), 0)).head<2>())) mark(ix, iy);
    }
  }
}

Eigen::AlignedBox2d UvOfQuad(const Building& b, const Surface& s) {
  Eigen::AlignedBox2d uv;
  for (const auto& c : s.corners) uv.extend(b.Unshear(c).head<2>());
  return uv;
}

void MarkFurniture(const Building& b, int floor, const OccupancyGridOptions& o, OccupancyGrid* g) {
  const double z0 = b.FloorZ(floor) + o.z_min_m, z1 = b.FloorZ(floor) + o.z_max_m;
  for (const WorldObject& obj : b.objects) {
    if (obj.floor != floor || obj.support >= 0) continue;
    Eigen::AlignedBox3d box;
    for (const auto& v : b.models.at(obj.model_id).mesh->vertices) box.extend(obj.T_world_obj * v.cast<double>());
    if (box.max().z() < z0 || box.min().z() > z1) continue;
    // Furniture stands axis-aligned in world: its footprint in the layout frame is exact for
    // Manhattan buildings and a bound otherwise.
    Eigen::AlignedBox2d uv;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d c((i & 1) ? box.max().x() : box.min().x(), (i & 2) ? box.max().y() : box.min().y(), 0);
      uv.extend(b.Unshear(c).head<2>());
    }
    ForCellsIn(b, *g, uv, [&](int ix, int iy) { g->at(ix, iy) = OccupancyGrid::kOccupied; });
  }
}

}  // namespace

Status OccupancyGridOptions::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("resolution_m", resolution_m, 0.005, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("z_min_m", z_min_m, 0.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("z_max_m", z_max_m, z_min_m, 10.0));
  return params::RequireInRange("margin_m", margin_m, 0.0, 100.0);
}

bool OccupancyGrid::CellOf(const Eigen::Vector2d& xy, int* ix, int* iy) const {
  const Eigen::Vector2d f = (xy - origin) / resolution_m;
  if (!(f.x() >= 0 && f.y() >= 0 && f.x() < width && f.y() < height)) return false;
  *ix = static_cast<int>(f.x());
  *iy = static_cast<int>(f.y());
  return true;
}

OccupancyGrid MakeOccupancyGrid(const Building& b, int floor, const OccupancyGridOptions& o) {
  PB_CHECK(o.Validate().ok()) << o.Validate().message();
  PB_CHECK(floor >= 0 && floor < b.params.num_floors);
  Eigen::AlignedBox2d footprint;
  for (const Room& r : b.rooms) {
    if (r.floor == floor) footprint.extend(WorldBounds(b, r.uv));
  }
  OccupancyGrid g;
  g.floor = floor;
  g.resolution_m = o.resolution_m;
  const double pad = o.margin_m + b.params.wall_thickness_m;
  g.origin = footprint.min() - Eigen::Vector2d::Constant(pad);
  g.width = static_cast<int>(std::ceil((footprint.sizes().x() + 2 * pad) / o.resolution_m));
  g.height = static_cast<int>(std::ceil((footprint.sizes().y() + 2 * pad) / o.resolution_m));
  g.cells.assign(static_cast<size_t>(g.width) * g.height, OccupancyGrid::kUnknown);
  auto set = [&g](int8_t value) { return [&g, value](int ix, int iy) { g.at(ix, iy) = value; }; };
  for (const Room& r : b.rooms) {
    if (r.floor == floor) ForCellsIn(b, g, r.uv, set(OccupancyGrid::kOccupied));  // no slab: a drop
  }
  for (const Surface& s : b.surfaces) {
    if (s.floor == floor && s.label == SurfaceLabel::kFloor) ForCellsIn(b, g, UvOfQuad(b, s), set(OccupancyGrid::kFree));
  }
  const double z0 = b.FloorZ(floor) + o.z_min_m, z1 = b.FloorZ(floor) + o.z_max_m;
  for (const SolidPiece& s : b.solids) {
    if (s.floor != floor || s.box.max().z() < z0 || s.box.min().z() > z1) continue;
    ForCellsIn(b, g, Eigen::AlignedBox2d(s.box.min().head<2>(), s.box.max().head<2>()), set(OccupancyGrid::kOccupied));
  }
  if (o.include_furniture) MarkFurniture(b, floor, o, &g);
  return g;
}

Status WriteMapServer(const OccupancyGrid& g, const std::string& dir, const std::string& stem) {
  std::string pgm = "P5\n" + std::to_string(g.width) + " " + std::to_string(g.height) + "\n255\n";
  const size_t header = pgm.size();
  pgm.resize(header + static_cast<size_t>(g.width) * g.height);
  for (int row = 0; row < g.height; ++row) {
    const int iy = g.height - 1 - row;  // the image's first row is the highest y
    for (int ix = 0; ix < g.width; ++ix) {
      const int8_t c = g.at(ix, iy);
      pgm[header + static_cast<size_t>(row) * g.width + ix] = static_cast<char>(
          c == OccupancyGrid::kOccupied ? kPgmOccupied : c == OccupancyGrid::kFree ? kPgmFree : kPgmUnknown);
    }
  }
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "image: " << stem << ".pgm\nmode: trinary\nresolution: " << g.resolution_m << "\norigin: [" << g.origin.x()
       << ", " << g.origin.y() << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  PB_RETURN_IF_ERROR(WriteFileAtomic(dir + "/" + stem + ".pgm", pgm));
  return WriteFileAtomic(dir + "/" + stem + ".yaml", yaml.str());
}

}  // namespace perceptbench::worlds
