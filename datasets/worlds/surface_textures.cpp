#include "datasets/worlds/surface_textures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "datasets/core/atomic_file.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/core/rng.h"

namespace perceptbench::worlds {
namespace {

using textures::SurfaceMaterial;

constexpr double kFacingProbeM = 0.25;  // a wall face's room is the one this far in front of its centre

Eigen::Vector3d Centroid(const Surface& s) { return (s.corners[0] + s.corners[1] + s.corners[2] + s.corners[3]) / 4; }

bool IsVertical(const Surface& s) { return std::abs(s.normal.z()) < 0.5; }

// Chart extent of a quad: [min, max] of (p . right, p . up) over its corners, metres.
Eigen::AlignedBox2d ChartBox(const Surface& s, const QuadChart& c) {
  Eigen::AlignedBox2d box;
  for (const auto& p : s.corners) box.extend(Eigen::Vector2d(p.dot(c.right), p.dot(c.up)));
  return box;
}

// The room a structural quad belongs to or faces (-1: outside).
int RoomOfSurface(const Building& b, const Surface& s) {
  if (s.room >= 0) return s.room;
  const Eigen::Vector3d probe = Centroid(s) + kFacingProbeM * s.normal;
  return b.RoomAt(s.floor, probe.head<2>());
}

bool IsEligiblePanel(const Surface& s, double min_panel_m) {
  if (s.label != SurfaceLabel::kWall || !IsVertical(s)) return false;
  const Eigen::Vector2d extent = ChartBox(s, ChartOf(s)).sizes();
  return extent.x() >= min_panel_m && extent.y() >= min_panel_m;
}

bool NearDoor(const Building& b, const Surface& s, double distance_m) {
  const Eigen::Vector2d c = Centroid(s).head<2>();
  for (const Door& d : b.doors) {
    if (d.floor == s.floor && (d.centre - c).norm() <= distance_m) return true;
  }
  return false;
}

// The repeated designs: wall designs (paint, paint, brick, ...), floor designs (wood, tiles, ...), ceiling.
std::vector<SurfaceMaterialInfo> RepeatedDesigns(const SurfaceTextureParams& p) {
  std::vector<SurfaceMaterialInfo> out;
  for (int i = 0; i < p.wall_designs; ++i) {
    out.push_back({"wall_design_" + std::to_string(i), i % 3 == 2 ? SurfaceMaterial::kBrick : SurfaceMaterial::kPaint});
  }
  for (int i = 0; i < p.floor_designs; ++i) {
    out.push_back({"floor_design_" + std::to_string(i), i % 2 == 0 ? SurfaceMaterial::kWood : SurfaceMaterial::kTiles});
  }
  out.push_back({"ceiling", SurfaceMaterial::kTiles});
  return out;
}

// Material index per surface: repeated designs by room, then the unique panels appended.
std::vector<int> AssignMaterials(const Building& b, const SurfaceTextureParams& p, bool planes_only, Rng& rng,
                                 std::vector<SurfaceMaterialInfo>* materials, int* eligible_count) {
  std::vector<int> wall_of_room(b.rooms.size() + 1), floor_of_room(b.rooms.size() + 1);
  std::uniform_int_distribution<int> wall_pick(0, p.wall_designs - 1), floor_pick(0, p.floor_designs - 1);
  for (size_t r = 0; r <= b.rooms.size(); ++r) {  // the last entry: outside (the facade)
    wall_of_room[r] = wall_pick(rng);
    floor_of_room[r] = p.wall_designs + floor_pick(rng);
  }
  const int ceiling = p.wall_designs + p.floor_designs;
  std::vector<int> of_surface(b.surfaces.size(), -1), eligible;
  for (size_t i = 0; i < b.surfaces.size(); ++i) {
    const Surface& s = b.surfaces[i];
    if (planes_only && s.label == SurfaceLabel::kStairs) continue;
    const int room = RoomOfSurface(b, s);
    const size_t key = room < 0 ? b.rooms.size() : static_cast<size_t>(room);
    if (s.label == SurfaceLabel::kCeiling) {
      of_surface[i] = ceiling;
    } else if (s.label == SurfaceLabel::kFloor || s.label == SurfaceLabel::kStairs) {
      of_surface[i] = floor_of_room[key];
    } else {
      of_surface[i] = wall_of_room[key];
      if (IsEligiblePanel(s, p.min_panel_m)) eligible.push_back(static_cast<int>(i));
    }
  }
  *eligible_count = static_cast<int>(eligible.size());
  const size_t k = static_cast<size_t>(std::lround(p.unique_share * eligible.size()));
  for (int i : RandomSubset(eligible, k, rng)) {
    const bool sign = NearDoor(b, b.surfaces[i], p.door_sign_distance_m);
    of_surface[i] = static_cast<int>(materials->size());
    materials->push_back({"panel_" + std::to_string(i), sign ? SurfaceMaterial::kDoorSign : SurfaceMaterial::kPoster,
                          true});
  }
  for (int m : of_surface) {
    if (m >= 0) ++(*materials)[m].surfaces;
  }
  return of_surface;
}

void AppendTexturedQuad(const Surface& s, const QuadChart& c, const Eigen::Vector2d& uv0, const Eigen::Vector2d& span_m,
                        Mesh* mesh) {
  const int base = static_cast<int>(mesh->vertices.size());
  for (const auto& p : s.corners) {
    mesh->vertices.push_back(p.cast<float>());
    mesh->normals.push_back(s.normal.cast<float>());
    const Eigen::Vector2d chart(p.dot(c.right), p.dot(c.up));
    mesh->uvs.push_back(((chart - uv0).array() / span_m.array()).cast<float>());
  }
  mesh->triangles.emplace_back(base, base + 1, base + 2);
  mesh->triangles.emplace_back(base, base + 2, base + 3);
}

// The texture of material `m`: a tile for a repeated design, the quad's own extent for a panel.
Result<RgbImage> MaterialImage(const Building& b, const SurfaceTextureParams& p, const SurfaceMaterialInfo& m,
                               const Eigen::Vector2d& extent_m, int room, uint64_t seed) {
  const uint64_t stream = StreamSeed(seed, m.name, "surface_texture");
  const std::string text = room >= 0 ? b.rooms[room].name : "";
  const int w = static_cast<int>(std::ceil(extent_m.x() * p.texels_per_m - 1e-9));
  const int h = static_cast<int>(std::ceil(extent_m.y() * p.texels_per_m - 1e-9));
  Result<RgbImage> image = textures::MakeSurfaceTexture(m.material, w, h, p.texels_per_m, stream, text);
  if (!image.ok()) return image.status().WithContext("surface texture " + m.name);
  return image;
}

}  // namespace

Status SurfaceTextureParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("unique_share", unique_share, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("texels_per_m", texels_per_m, 10.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("tile_m", tile_m, 0.3, 10.0));
  if (tile_m * texels_per_m < 8.0) return params::FieldError("tile_m", "tile_m * texels_per_m must be >= 8 texels");
  if (wall_designs < 1 || wall_designs > 64) return params::FieldError("wall_designs", "must be in [1, 64]");
  if (floor_designs < 1 || floor_designs > 64) return params::FieldError("floor_designs", "must be in [1, 64]");
  PB_RETURN_IF_ERROR(params::RequireInRange("min_panel_m", min_panel_m, 0.1, 10.0));
  return params::RequireInRange("door_sign_distance_m", door_sign_distance_m, 0.0, 100.0);
}

QuadChart ChartOf(const Surface& s) {
  QuadChart c;
  c.up = IsVertical(s) ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  c.up = (c.up - c.up.dot(s.normal) * s.normal).normalized();  // exactly in the plane
  c.right = c.up.cross(s.normal).normalized();
  return c;
}

Result<TexturedStructure> TextureStructure(const Building& b, const SurfaceTextureParams& p, uint64_t seed,
                                           bool planes_only) {
  PB_RETURN_IF_ERROR(p.Validate().WithContext("surface textures"));
  TexturedStructure out;
  out.materials = RepeatedDesigns(p);
  Rng rng(StreamSeed(seed, "building", "surface_materials"));
  out.material_of_surface = AssignMaterials(b, p, planes_only, rng, &out.materials, &out.eligible_wall_faces);
  out.meshes.resize(out.materials.size());
  const Eigen::Vector2d tile(p.tile_m, p.tile_m);
  for (size_t i = 0; i < out.materials.size(); ++i) {
    if (!out.materials[i].unique) {
      PB_ASSIGN_OR_RETURN(RgbImage image, MaterialImage(b, p, out.materials[i], tile, -1, seed));
      out.meshes[i].texture = std::make_shared<const RgbImage>(std::move(image));
    }
  }
  for (size_t i = 0; i < b.surfaces.size(); ++i) {
    const int m = out.material_of_surface[i];
    if (m < 0) continue;
    const Surface& s = b.surfaces[i];
    const QuadChart c = ChartOf(s);
    if (!out.materials[m].unique) {
      AppendTexturedQuad(s, c, Eigen::Vector2d::Zero(), tile, &out.meshes[m]);
      continue;
    }
    ++out.unique_faces;
    const Eigen::AlignedBox2d box = ChartBox(s, c);
    PB_ASSIGN_OR_RETURN(RgbImage image, MaterialImage(b, p, out.materials[m], box.sizes(), RoomOfSurface(b, s), seed));
    // The image covers whole texels, so its span is a little larger than the quad's extent.
    const Eigen::Vector2d span(image.width / p.texels_per_m, image.height / p.texels_per_m);
    out.meshes[m].texture = std::make_shared<const RgbImage>(std::move(image));
    AppendTexturedQuad(s, c, box.min(), span, &out.meshes[m]);
  }
  return out;
}

Status ExportTexturedStructure(const TexturedStructure& t, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return IoError(dir + ": cannot create directory: " + ec.message());
  nlohmann::json materials = nlohmann::json::array();
  for (size_t i = 0; i < t.materials.size(); ++i) {
    const SurfaceMaterialInfo& m = t.materials[i];
    const bool written = !t.meshes[i].triangles.empty();
    if (written) PB_RETURN_IF_ERROR(SaveMeshPly(t.meshes[i], dir + "/" + m.name + ".ply"));
    materials.push_back({{"name", m.name}, {"kind", params::EnumToString(m.material)}, {"unique", m.unique},
                         {"surfaces", m.surfaces}, {"file", written ? nlohmann::json(m.name + ".ply") : nlohmann::json()}});
  }
  const nlohmann::json j = {{"frame", "world, metres, z up"}, {"materials", materials},
                            {"material_of_surface", t.material_of_surface},
                            {"eligible_wall_faces", t.eligible_wall_faces}, {"unique_faces", t.unique_faces}};
  return WriteFileAtomic(dir + "/materials.json", j.dump(1));
}

}  // namespace perceptbench::worlds
