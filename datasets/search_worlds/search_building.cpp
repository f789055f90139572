#include "datasets/search_worlds/search_building.h"

#include <cmath>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::search_worlds {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A quad with `normal`, its corners ordered counter-clockwise seen from the side it faces.
worlds::Surface Quad(std::array<Eigen::Vector3d, 4> corners, const Eigen::Vector3d& normal, worlds::SurfaceLabel label,
                     int room) {
  worlds::Surface s;
  s.label = label;
  s.room = room;
  if ((corners[1] - corners[0]).cross(corners[2] - corners[1]).dot(normal) < 0) std::swap(corners[1], corners[3]);
  s.corners = corners;
  s.normal = normal;
  return s;
}

// The four sides and the top of the box [lo, hi] (world, metres) as wall quads.
void AppendBoxQuads(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<worlds::Surface>* out) {
  using V = Eigen::Vector3d;
  const auto wall = worlds::SurfaceLabel::kWall;
  out->push_back(Quad({V(lo.x(), lo.y(), lo.z()), V(lo.x(), hi.y(), lo.z()), V(lo.x(), hi.y(), hi.z()),
                       V(lo.x(), lo.y(), hi.z())}, -V::UnitX(), wall, -1));
  out->push_back(Quad({V(hi.x(), lo.y(), lo.z()), V(hi.x(), hi.y(), lo.z()), V(hi.x(), hi.y(), hi.z()),
                       V(hi.x(), lo.y(), hi.z())}, V::UnitX(), wall, -1));
  out->push_back(Quad({V(lo.x(), lo.y(), lo.z()), V(hi.x(), lo.y(), lo.z()), V(hi.x(), lo.y(), hi.z()),
                       V(lo.x(), lo.y(), hi.z())}, -V::UnitY(), wall, -1));
  out->push_back(Quad({V(lo.x(), hi.y(), lo.z()), V(hi.x(), hi.y(), lo.z()), V(hi.x(), hi.y(), hi.z()),
                       V(lo.x(), hi.y(), hi.z())}, V::UnitY(), wall, -1));
  out->push_back(Quad({V(lo.x(), lo.y(), hi.z()), V(hi.x(), lo.y(), hi.z()), V(hi.x(), hi.y(), hi.z()),
                       V(lo.x(), hi.y(), hi.z())}, V::UnitZ(), wall, -1));
}

CadModel StandModel(const SearchBuildingParams& p) {
  Mesh mesh = procedural::MakeBox(p.stand_side_m, p.stand_side_m, p.stand_height_m);
  mesh.colors.assign(mesh.vertices.size(), Eigen::Vector3f(0.35f, 0.25f, 0.18f));  // dark wood
  CadModel stand;
  stand.id = "stand";
  stand.category = "stand";
  stand.mesh = std::make_shared<const Mesh>(std::move(mesh));
  return stand;
}

}  // namespace

Status SearchBuildingParams::Validate() const {
  if (categories.empty()) return InvalidInput("categories: list at least one product category");
  if (!(stand_height_m >= 0 && stand_height_m <= 2)) return InvalidInput("stand_height_m: in [0, 2] m");
  if (!(stand_side_m > 0 && stand_side_m <= 1)) return InvalidInput("stand_side_m: in (0, 1] m");
  if (!(wall_height_m > 0 && wall_height_m <= 10)) return InvalidInput("wall_height_m: in (0, 10] m");
  return texture.Validate();
}

std::vector<CellBox> OccupiedBoxes(const worlds::OccupancyGrid& grid) {
  std::vector<CellBox> done, open;  // open: boxes whose last row is the previous row
  for (int iy = 0; iy <= grid.height; ++iy) {
    std::vector<CellBox> runs;
    for (int ix = 0; iy < grid.height && ix < grid.width;) {
      if (grid.at(ix, iy) != worlds::OccupancyGrid::kOccupied) {
        ++ix;
        continue;
      }
      int end = ix;
      while (end < grid.width && grid.at(end, iy) == worlds::OccupancyGrid::kOccupied) ++end;
      runs.push_back({ix, iy, end, iy + 1});
      ix = end;
    }
    std::vector<CellBox> next;
    for (CellBox run : runs) {
      for (auto it = open.begin(); it != open.end(); ++it) {
        if (it->x0 == run.x0 && it->x1 == run.x1) {
          run.y0 = it->y0;
          open.erase(it);
          break;
        }
      }
      next.push_back(run);
    }
    done.insert(done.end(), open.begin(), open.end());
    open = std::move(next);
  }
  return done;
}

Result<SearchBuilding> MakeSearchBuilding(const SearchWorld& world, const SearchBuildingParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  SearchBuilding out;
  worlds::Building& b = out.building;
  b.seed = world.seed;
  b.params.floor_height_m = params.wall_height_m;
  const worlds::OccupancyGrid& g = world.grid;
  const Eigen::Vector2d lo = g.origin, hi = g.origin + g.resolution_m * Eigen::Vector2d(g.width, g.height);
  worlds::Room room;
  room.type = worlds::RoomType::kOffice;
  room.name = "f0_search_room_0";
  room.uv = Eigen::AlignedBox2d(lo, hi);
  room.polygon = {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
  room.centre = 0.5 * (lo + hi);
  b.rooms.push_back(room);
  b.surfaces.push_back(Quad({Eigen::Vector3d(lo.x(), lo.y(), 0), Eigen::Vector3d(hi.x(), lo.y(), 0),
                             Eigen::Vector3d(hi.x(), hi.y(), 0), Eigen::Vector3d(lo.x(), hi.y(), 0)},
                            Eigen::Vector3d::UnitZ(), worlds::SurfaceLabel::kFloor, 0));
  for (const CellBox& c : OccupiedBoxes(g)) {
    const Eigen::Vector2d a = g.origin + g.resolution_m * Eigen::Vector2d(c.x0, c.y0);
    const Eigen::Vector2d z = g.origin + g.resolution_m * Eigen::Vector2d(c.x1, c.y1);
    AppendBoxQuads({a.x(), a.y(), 0.0}, {z.x(), z.y(), params.wall_height_m}, &b.surfaces);
  }
  textures::ProductLibrarySpec spec;
  spec.categories = params.categories;
  spec.instances_per_category = static_cast<int>((world.objects.size() + params.categories.size() - 1) /
                                                 params.categories.size());
  spec.seed = StreamSeed(world.seed, "", "products");
  spec.texture = params.texture;
  PB_ASSIGN_OR_RETURN(std::vector<CadModel> products, textures::MakeProductLibrary(spec));
  b.models["stand"] = StandModel(params);
  Rng yaw_rng(StreamSeed(world.seed, "", "product_yaw"));
  std::uniform_real_distribution<double> yaw(0.0, 2 * kPi);
  for (size_t i = 0; i < world.objects.size(); ++i) {
    // Category-major library: candidate i takes category i % C, instance i / C.
    const size_t c = i % params.categories.size(), k = i / params.categories.size();
    const CadModel& product = products.at(c * spec.instances_per_category + k);
    b.models[product.id] = product;
    const Eigen::Vector2d xy = world.objects[i];
    worlds::WorldObject stand{"stand_" + std::to_string(i), "stand", "stand", 0, 0, -1, Pose::Identity()};
    stand.T_world_obj.translation() = Eigen::Vector3d(xy.x(), xy.y(), 0.5 * params.stand_height_m);
    const int stand_index = static_cast<int>(b.objects.size());
    b.objects.push_back(stand);
    const Eigen::AlignedBox3f box = product.mesh->Bounds();
    worlds::WorldObject obj{"obj_" + std::to_string(i), product.id, product.category, 0, 0, stand_index,
                            Pose::Identity()};
    obj.T_world_obj.linear() = Eigen::AngleAxisd(yaw(yaw_rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    obj.T_world_obj.translation() = Eigen::Vector3d(xy.x(), xy.y(), params.stand_height_m - box.min().z());
    out.object_of_candidate.push_back(static_cast<int>(b.objects.size()));
    out.centres.push_back(obj.T_world_obj * box.center().cast<double>());
    b.objects.push_back(obj);
  }
  return out;
}

}  // namespace perceptbench::search_worlds
