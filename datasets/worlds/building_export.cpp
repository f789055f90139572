#include "datasets/worlds/building_export.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

#include "datasets/core/atomic_file.h"
#include "datasets/core/params_codec.h"
#include "datasets/mesh_io/mesh_loader.h"

namespace perceptbench::worlds {
namespace {

using nlohmann::json;

Eigen::Vector3f LabelColor(SurfaceLabel label) {
  switch (label) {
    case SurfaceLabel::kWall: return {0.85f, 0.84f, 0.80f};
    case SurfaceLabel::kFloor: return {0.45f, 0.40f, 0.35f};
    case SurfaceLabel::kCeiling: return {0.95f, 0.95f, 0.95f};
    case SurfaceLabel::kDoor: return {0.50f, 0.33f, 0.20f};
    case SurfaceLabel::kWindow: return {0.60f, 0.70f, 0.80f};
    case SurfaceLabel::kStairs: return {0.55f, 0.55f, 0.55f};
  }
  return {0.7f, 0.7f, 0.7f};
}

json Xy(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }
json Xyz(const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); }

json PoseJson(const Pose& T) {
  json m = json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m.push_back(T.matrix()(r, c));
  }
  return m;
}

json RoomsJson(const Building& b) {
  json rooms = json::array();
  for (const Room& r : b.rooms) {
    json poly = json::array();
    for (const auto& p : r.polygon) poly.push_back(Xy(p));
    rooms.push_back({{"id", r.id}, {"name", r.name}, {"floor", r.floor}, {"type", RoomTypeName(r.type)},
                     {"polygon", poly}, {"centre", Xy(r.centre)}, {"area_m2", r.uv.volume()}});
  }
  return rooms;
}

json OpeningsJson(const Building& b) {
  json doors = json::array(), windows = json::array(), stairs = json::array();
  for (const Door& d : b.doors) {
    doors.push_back({{"id", d.id}, {"floor", d.floor}, {"rooms", {d.room_a, d.room_b}}, {"centre", Xy(d.centre)},
                     {"normal", Xy(d.normal)}, {"width_m", d.width_m}, {"height_m", d.height_m}});
  }
  for (const Window& w : b.windows) {
    windows.push_back({{"id", w.id}, {"floor", w.floor}, {"room", w.room}, {"centre", Xy(w.centre)},
                       {"width_m", w.width_m}, {"sill_m", w.sill_m}, {"height_m", w.height_m}});
  }
  for (const Stair& s : b.stairs) {
    stairs.push_back({{"id", s.id}, {"floor_lower", s.floor_lower}, {"rooms", {s.room_lower, s.room_upper}},
                      {"bottom", Xyz(s.bottom)}, {"top", Xyz(s.top)}, {"steps", s.steps}, {"width_m", s.width_m}});
  }
  return {{"doors", doors}, {"windows", windows}, {"stairs", stairs}};
}

json ObjectsJson(const Building& b) {
  json objects = json::array();
  for (const WorldObject& o : b.objects) {
    objects.push_back({{"id", o.id}, {"model_id", o.model_id}, {"label", o.label}, {"floor", o.floor},
                       {"room", o.room}, {"support", o.support < 0 ? json(nullptr) : json(b.objects[o.support].id)},
                       {"T_world_obj", PoseJson(o.T_world_obj)}});
  }
  return objects;
}

void AppendQuad(const Surface& s, Mesh* mesh) {
  const int base = static_cast<int>(mesh->vertices.size());
  for (const auto& c : s.corners) {
    mesh->vertices.push_back(c.cast<float>());
    mesh->normals.push_back(s.normal.cast<float>());
    mesh->colors.push_back(LabelColor(s.label));
  }
  mesh->triangles.emplace_back(base, base + 1, base + 2);
  mesh->triangles.emplace_back(base, base + 2, base + 3);
}

}  // namespace

Mesh StructureMesh(const Building& b, bool planes_only) {
  Mesh mesh;
  for (const Surface& s : b.surfaces) {
    if (planes_only && s.label == SurfaceLabel::kStairs) continue;
    AppendQuad(s, &mesh);
  }
  return mesh;
}

Mesh ObjectsMesh(const Building& b) {
  Mesh mesh;
  for (const WorldObject& o : b.objects) {
    Mesh part = *b.models.at(o.model_id).mesh;
    const Eigen::Matrix3f R = o.T_world_obj.linear().cast<float>();
    const Eigen::Vector3f t = o.T_world_obj.translation().cast<float>();
    for (auto& v : part.vertices) v = R * v + t;
    for (auto& n : part.normals) n = R * n;
    if (part.normals.empty()) part.ComputeVertexNormals();
    if (part.colors.empty()) part.colors.assign(part.vertices.size(), Eigen::Vector3f(0.7f, 0.7f, 0.7f));
    mesh.Append(part);
  }
  return mesh;
}

Mesh BuildingMesh(const Building& b) {
  Mesh mesh = StructureMesh(b, /*planes_only=*/false);
  const Mesh objects = ObjectsMesh(b);
  if (!objects.vertices.empty()) mesh.Append(objects);
  return mesh;
}

std::string BuildingJson(const Building& b) {
  json floors = json::array();
  for (int f = 0; f < b.params.num_floors; ++f) {
    floors.push_back({{"index", f}, {"z_floor_m", b.FloorZ(f)}, {"z_ceiling_m", b.FloorZ(f) + b.params.ceiling_height_m},
                      {"occupancy_yaml", "floor_" + std::to_string(f) + ".yaml"}});
  }
  json graph = json::array();
  for (const Connection& c : b.connections) {
    graph.push_back({{"rooms", {c.room_a, c.room_b}}, {"via", c.stairs ? "stairs" : "door"}, {"id", c.via}});
  }
  std::map<std::string, int> counts;
  for (const Surface& s : b.surfaces) ++counts[SurfaceLabelName(s.label)];
  for (const WorldObject& o : b.objects) ++counts[o.label];
  json j = {{"generator", "perceptbench_worlds_v1"}, {"seed", b.seed}, {"params", params::ToJson(b.params)},
            {"frame", "world, metres, z up; floor k at z = k * floor_height_m"},
            {"floors", floors}, {"rooms", RoomsJson(b)}, {"connectivity", graph}, {"objects", ObjectsJson(b)},
            {"label_counts", counts}};
  j.update(OpeningsJson(b));
  return j.dump(1);
}

std::string PlanesJson(const Building& b) {
  json planes = json::array();
  for (const Surface& s : b.surfaces) {
    if (s.label == SurfaceLabel::kStairs) continue;
    json corners = json::array();
    for (const auto& c : s.corners) corners.push_back(Xyz(c));
    planes.push_back({{"label", SurfaceLabelName(s.label)}, {"floor", s.floor}, {"room", s.room}, {"corners", corners},
                      {"normal", Xyz(s.normal)}, {"d", s.normal.dot(s.corners[0])}});
  }
  return json{{"frame", "world, metres, z up; plane n.p = d, n outward"}, {"planes", planes}}.dump(1);
}

Status ExportBuilding(const Building& b, const std::string& dir, const OccupancyGridOptions& grid) {
  PB_RETURN_IF_ERROR(grid.Validate().WithContext("occupancy grid"));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return IoError(dir + ": cannot create directory: " + ec.message());
  PB_RETURN_IF_ERROR(SaveMeshPly(BuildingMesh(b), dir + "/building.ply"));
  PB_RETURN_IF_ERROR(SaveMeshPly(StructureMesh(b, true), dir + "/planes_only.ply"));
  PB_RETURN_IF_ERROR(WriteFileAtomic(dir + "/building.json", BuildingJson(b)));
  PB_RETURN_IF_ERROR(WriteFileAtomic(dir + "/planes_only.json", PlanesJson(b)));
  for (int f = 0; f < b.params.num_floors; ++f) {
    PB_RETURN_IF_ERROR(WriteMapServer(MakeOccupancyGrid(b, f, grid), dir, "floor_" + std::to_string(f)));
  }
  return Status::Ok();
}

}  // namespace perceptbench::worlds
