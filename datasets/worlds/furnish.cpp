// Furniture (box-part tables, desks, shelves, counters) per room type, placed clear of walls, doors
// and each other, and CAD library objects on every supporting surface, composed by the table-top
// scene generator (stable resting poses or upright, no interpenetration) with classes drawn from the
// room type's row of the co-occurrence table.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <set>

#include "datasets/procedural/cad_library.h"
#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"
#include "datasets/scenes/tabletop.h"
#include "datasets/worlds/layout_internal.h"

namespace perceptbench::worlds::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A horizontal surface objects rest on, in the furniture's footprint frame (z = 0 on the floor).
struct Support {
  Eigen::Vector2d size;     // metres
  double z = 0.0;           // top above the floor
  double clearance = 0.5;   // free height above it
};

/// Sizes are typical office furniture (no paper gives them).
struct FurnitureKind {
  const char* label;
  double sx, sy, h;  // footprint and height, metres
  int boards;        // shelves: boards below the top; 0 = a table-like top on legs, -1 = a solid block
};
constexpr FurnitureKind kTable{"table", 1.2, 0.8, 0.75, 0};
constexpr FurnitureKind kMeetingTable{"table", 2.4, 1.2, 0.75, 0};
constexpr FurnitureKind kDesk{"desk", 1.4, 0.7, 0.74, 0};
constexpr FurnitureKind kShelf{"shelf", 0.9, 0.35, 1.8, 3};
constexpr FurnitureKind kCounter{"counter", 2.0, 0.6, 0.9, -1};

std::vector<FurnitureKind> FurnitureOf(RoomType type) {
  switch (type) {
    case RoomType::kOffice: return {kDesk, kShelf};
    case RoomType::kKitchen: return {kCounter, kTable};
    case RoomType::kLab: return {kTable, kTable, kShelf};
    case RoomType::kMeetingRoom: return {kMeetingTable};
    default: return {};
  }
}

void AddBox(Mesh* mesh, double sx, double sy, double sz, const Eigen::Vector3d& centre, const Eigen::Vector3f& rgb) {
  Mesh box = procedural::MakeBox(sx, sy, sz);
  procedural::TransformMesh(box, Eigen::Affine3d(Eigen::Translation3d(centre)));
  procedural::SetUniformColor(box, rgb);
  mesh->Append(box);
}

// The furniture model (origin at its bounding-box centre, as the CAD library's) and its supports.
CadModel MakeFurniture(const FurnitureKind& k, std::vector<Support>* supports) {
  auto mesh = std::make_shared<Mesh>();
  const Eigen::Vector3f wood(0.55f, 0.42f, 0.30f), grey(0.6f, 0.6f, 0.62f);
  const double top = 0.04, leg = 0.05;
  if (k.boards < 0) {
    AddBox(mesh.get(), k.sx, k.sy, k.h, {0, 0, k.h / 2}, grey);
    supports->push_back({{k.sx - 0.04, k.sy - 0.04}, k.h, 0.5});
  } else if (k.boards == 0) {
    AddBox(mesh.get(), k.sx, k.sy, top, {0, 0, k.h - top / 2}, wood);
    for (int i = 0; i < 4; ++i) {
      const double x = (i % 2 ? 1 : -1) * (k.sx / 2 - leg), y = (i / 2 ? 1 : -1) * (k.sy / 2 - leg);
      AddBox(mesh.get(), leg, leg, k.h - top, {x, y, (k.h - top) / 2}, wood);
    }
    supports->push_back({{k.sx - 0.04, k.sy - 0.04}, k.h, 0.5});
  } else {
    const double side = 0.02, pitch = k.h / (k.boards + 1);
    AddBox(mesh.get(), side, k.sy, k.h, {-(k.sx - side) / 2, 0, k.h / 2}, wood);
    AddBox(mesh.get(), side, k.sy, k.h, {(k.sx - side) / 2, 0, k.h / 2}, wood);
    for (int i = 0; i <= k.boards + 1; ++i) {
      const double z = std::max(side / 2, std::min(k.h - side / 2, i * pitch));
      AddBox(mesh.get(), k.sx - 2 * side, k.sy, side, {0, 0, z}, wood);
      if (i <= k.boards) supports->push_back({{k.sx - 2 * side - 0.04, k.sy - 0.04}, z + side / 2, pitch - side});
    }
    supports->back().clearance = 0.5;  // the top board
  }
  for (auto& v : mesh->vertices) v.z() -= static_cast<float>(k.h / 2);
  CadModel m;
  m.category = k.label;
  m.mesh = mesh;
  m.center_of_mass = Eigen::Vector3f::Zero();
  m.metadata["interpenetrating_parts"] = k.boards < 0 ? "false" : "true";
  m.metadata["support"] = "true";
  return m;
}

bool BoxesOverlap(const Eigen::AlignedBox2d& a, const Eigen::AlignedBox2d& b) { return a.intersects(b); }

// The world-axis rectangle inside room `r` at least `margin` (perpendicular) from its wall centre lines.
Eigen::AlignedBox2d InnerRect(const Building& b, const Room& r, double margin) {
  const double d = margin * std::sqrt(1.0 + b.shear * b.shear);  // along u, for the tilted cross walls
  const double va = r.uv.min().y() + margin, vb = r.uv.max().y() - margin;
  const double x0 = r.uv.min().x() + d + std::max(b.shear * va, b.shear * vb);
  const double x1 = r.uv.max().x() - d + std::min(b.shear * va, b.shear * vb);
  return Eigen::AlignedBox2d(Eigen::Vector2d(x0, va), Eigen::Vector2d(x1, vb));
}

std::string ObjectId(size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "obj_%04zu", index);
  return buf;
}

// Chooses distinct models for one support (classes by the room's co-occurrence row) and returns them.
Result<std::vector<CadModel>> DrawModels(Building* b, RoomType type, const Support& s, Rng& rng) {
  const BuildingParams& p = b->params;
  std::vector<const CooccurrenceEntry*> row;
  std::vector<double> w;
  for (const auto& e : p.cooccurrence) {
    if (e.room_type == type && e.weight > 0) {
      row.push_back(&e);
      w.push_back(e.weight);
    }
  }
  std::vector<CadModel> out;
  if (row.empty()) return out;
  std::discrete_distribution<int> pick(w.begin(), w.end());
  std::uniform_int_distribution<int> variant(0, p.cad_variants - 1);
  const int n = std::uniform_int_distribution<int>(p.objects_per_surface_min, p.objects_per_surface_max)(rng);
  std::set<std::string> ids;
  for (int i = 0; i < n; ++i) {
    const std::string& category = row[pick(rng)]->object_class;
    const int v = variant(rng);
    const std::string id = procedural::CadModelId(category, v);
    if (!b->models.count(id)) {
      PB_ASSIGN_OR_RETURN(CadModel m, procedural::MakeCadModel(category, v, b->seed));
      b->models[id] = std::move(m);
    }
    const CadModel& m = b->models[id];
    const Eigen::Vector3f ext = m.mesh->Bounds().sizes();
    const double height = p.objects_upright ? ext.z() : ext.maxCoeff();
    if (height < s.clearance && ext.head<2>().maxCoeff() < s.size.minCoeff() - 0.05 && ids.insert(id).second) {
      out.push_back(m);
    }
  }
  return out;
}

// Objects on one support of furniture `furniture` (pose T_world_furniture, origin on its floor).
Status PlaceOnSupport(Building* b, int furniture, const Pose& T_floor, const Support& s, Rng& rng) {
  const WorldObject parent = b->objects[furniture];
  PB_ASSIGN_OR_RETURN(std::vector<CadModel> models, DrawModels(b, b->rooms[parent.room].type, s, rng));
  TabletopSceneParams tp;
  tp.table_height_m = s.z;
  tp.table_size_x_m = s.size.x();
  tp.table_size_y_m = s.size.y();
  tp.table_thickness_m = std::min(0.02, s.z);
  tp.upright = b->params.objects_upright;
  tp.min_gap_m = 0.01;
  tp.max_scene_attempts = 20;
  tp.camera_height_min_m = s.z + 0.5;  // cameras are not used; these only satisfy Validate
  tp.camera_height_max_m = s.z + 0.6;
  const uint64_t seed = StreamSeed(b->seed, parent.id + "_" + std::to_string(s.z), "worlds_objects");
  while (!models.empty()) {
    Result<Scene> scene = MakeTabletopScene(models, tp, seed);
    if (!scene.ok()) {
      models.pop_back();  // too many for this surface: one fewer
      continue;
    }
    for (const ObjectInstance& o : scene->objects) {
      WorldObject w;
      w.id = ObjectId(b->objects.size());
      w.model_id = o.model_id;
      w.label = b->models.at(o.model_id).category;
      w.floor = parent.floor;
      w.room = parent.room;
      w.support = furniture;
      w.T_world_obj = T_floor * o.T_world_obj;
      b->objects.push_back(w);
    }
    break;
  }
  return Status::Ok();
}

// Keep-out boxes of a room: door zones (a door's width plus 1 m around its centre).
std::vector<Eigen::AlignedBox2d> DoorZones(const Building& b, const Room& r) {
  std::vector<Eigen::AlignedBox2d> zones;
  for (const Door& d : b.doors) {
    if (d.room_a != r.id && d.room_b != r.id) continue;
    const double reach = d.width_m / 2 + 1.0;
    zones.emplace_back(d.centre - Eigen::Vector2d::Constant(reach), d.centre + Eigen::Vector2d::Constant(reach));
  }
  return zones;
}

Status FurnishRoom(Building* b, const Room& r, Rng& rng) {
  const BuildingParams& p = b->params;
  const Eigen::AlignedBox2d inner = InnerRect(*b, r, p.wall_thickness_m / 2 + p.furniture_clearance_m);
  std::vector<Eigen::AlignedBox2d> taken = DoorZones(*b, r);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const FurnitureKind& k : FurnitureOf(r.type)) {
    std::vector<Support> supports;
    CadModel model = MakeFurniture(k, &supports);
    for (int attempt = 0; attempt < 50; ++attempt) {
      const bool turned = unit(rng) < 0.5;
      const Eigen::Vector2d half = turned ? Eigen::Vector2d(k.sy / 2, k.sx / 2) : Eigen::Vector2d(k.sx / 2, k.sy / 2);
      const Eigen::Vector2d span = inner.sizes() - 2 * half;
      if (span.minCoeff() <= 0) break;
      const Eigen::Vector2d c = inner.min() + half + Eigen::Vector2d(unit(rng) * span.x(), unit(rng) * span.y());
      const Eigen::AlignedBox2d box(c - half, c + half);
      const Eigen::Vector2d gap = Eigen::Vector2d::Constant(p.furniture_clearance_m);
      bool free = true;
      for (const auto& t : taken) free = free && !BoxesOverlap(Eigen::AlignedBox2d(box.min() - gap, box.max() + gap), t);
      if (!free) continue;
      taken.push_back(box);
      Pose T_floor = Pose::Identity();
      T_floor.translation() = Eigen::Vector3d(c.x(), c.y(), b->FloorZ(r.floor));
      T_floor.linear() = Eigen::AngleAxisd(turned ? kPi / 2 : 0.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      model.id = "furniture_" + ObjectId(b->objects.size());
      WorldObject w{ObjectId(b->objects.size()), model.id, k.label, r.floor, r.id, -1, T_floor};
      w.T_world_obj.translation().z() += k.h / 2;
      b->models[model.id] = model;
      b->objects.push_back(w);
      const int index = static_cast<int>(b->objects.size()) - 1;
      for (const Support& s : supports) PB_RETURN_IF_ERROR(PlaceOnSupport(b, index, T_floor, s, rng));
      break;
    }
  }
  return Status::Ok();
}

}  // namespace

Status Furnish(Building* b) {
  if (!b->params.furnished) return Status::Ok();
  Rng rng(StreamSeed(b->seed, "building", "worlds_furniture"));
  for (const Room& r : b->rooms) PB_RETURN_IF_ERROR(FurnishRoom(b, r, rng).WithContext(r.name));
  return Status::Ok();
}

}  // namespace perceptbench::worlds::internal
