// Textures on the walls, floors and ceilings of a building (issue 14): every structural quad gets a
// material from datasets/textures/surface_textures.h. Repeated designs are shared by many places
// (perceptual aliasing): each room draws one wall design and one floor design from small seeded
// sets, every ceiling has the same tiles. Unique panels (a poster, or a door sign naming the room when
// the wall face is beside a door) are drawn for a share of the large wall faces (distinctive places).
//
// UV mapping per planar quad, in metres (no stretching): a quad with outward normal n has the chart
// axes up = +z (vertical quads) or +y (floors, ceilings) and right = up x n, so a texture reads
// unmirrored from the side the quad faces; a texel covers 1 / texels_per_m metres along both axes.
// Repeated designs tile (GL_REPEAT) with u = (p . right) / tile_m, v = (p . up) / tile_m from the world
// origin, so a pattern runs on across neighbouring quads; a unique panel is one image of the quad's
// own extent (its lower-left chart corner at uv (0, 0)).
//
// Frames: world, metres, z up (building.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/textures/surface_textures.h"
#include "datasets/worlds/building.h"

namespace perceptbench::worlds {

struct SurfaceTextureParams {
  // Share of the eligible wall faces (vertical wall quads at least min_panel_m on both sides, i.e. the
  // room-facing sides of wall pieces) that carry a unique panel; the rest carry their room's repeated
  // wall design. 0 = only repeated designs (maximal aliasing), 1 = every eligible face distinctive.
  double unique_share = 0.25;
  // Texel density: 100 texels per metre = 1 cm texels, about the footprint of a 640 x 480 Kinect-v1
  // pixel (fx 525) at 5 m, the far end of indoor viewing distances; nearer views magnify. Not from a paper.
  double texels_per_m = 100.0;
  double tile_m = 1.2;        // side of a repeated design's tile, metres (a multiple of brick, plank and tile sizes)
  int wall_designs = 4;       // distinct repeated wall designs (paint or brick) shared by all rooms
  int floor_designs = 3;      // distinct repeated floor designs (wood or tiles)
  double min_panel_m = 0.5;   // a wall face narrower or lower than this keeps the repeated design
  double door_sign_distance_m = 1.5;  // a unique face whose centre is this close to a door (xy) is a door sign
  /// Names the bad field.
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("unique_share", unique_share);
    f("texels_per_m", texels_per_m);
    f("tile_m", tile_m);
    f("wall_designs", wall_designs);
    f("floor_designs", floor_designs);
    f("min_panel_m", min_panel_m);
    f("door_sign_distance_m", door_sign_distance_m);
  }
};

struct SurfaceMaterialInfo {
  std::string name;  // "wall_design_2", "floor_design_0", "ceiling", "panel_17" (surface index)
  textures::SurfaceMaterial material = textures::SurfaceMaterial::kPaint;
  bool unique = false;  // a panel used by one surface only
  int surfaces = 0;     // how many quads carry it
};

/// The textured structure: one mesh per material (Mesh::texture set, uvs as above, flat normals,
/// world frame), ready for Renderer::Upload; `material_of_surface[i]` indexes `materials` and `meshes`
/// for Building::surfaces[i]. A repeated design no room drew has an empty mesh (skip it at Upload).
struct TexturedStructure {
  std::vector<SurfaceMaterialInfo> materials;
  std::vector<Mesh> meshes;
  std::vector<int> material_of_surface;
  int eligible_wall_faces = 0;  // faces that could carry a unique panel
  int unique_faces = 0;         // = round(unique_share * eligible_wall_faces)
};

/// Textures the structure of `building` (with `planes_only`, without the stairs, whose quads then get
/// material -1). A pure function of (building, params, seed). Errors: invalid params (named), a
/// texture that cannot be made (named by the material).
Result<TexturedStructure> TextureStructure(const Building& building, const SurfaceTextureParams& params,
                                           uint64_t seed, bool planes_only = false);

/// Writes into `dir` (created): `<material name>.ply` for every material with quads (its texture beside
/// it as `<material name>_texture.png`, SaveMeshPly's convention) and `materials.json` (per material:
/// name, kind, unique, surfaces, file; per structural surface: its material index or -1), atomically.
Status ExportTexturedStructure(const TexturedStructure& textured, const std::string& dir);

/// The chart axes of a quad (unit, in its plane): texture coordinates grow along right and up.
struct QuadChart {
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};
QuadChart ChartOf(const Surface& surface);

}  // namespace perceptbench::worlds
