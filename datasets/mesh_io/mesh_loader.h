// Mesh import (assimp) and PLY export for real CAD / scanned meshes: OBJ, PLY, STL, OFF, glTF and GLB.
//
// Every file is untrusted (reliability.md F1/F2, guarantee G2). LoadMesh
//   1. accepts only the extensions in SupportedMeshExtensions() and files up to MeshLoadOptions::max_file_bytes,
//   2. pre-screens the bytes before assimp sees them: PLY headers (declared element counts must fit in the
//      file), OFF counts, binary STL face count against the file size, OBJ face indices against the vertex
//      counts, GLB chunk table and glTF accessor / buffer-view / buffer sizes (huge declared counts are how
//      assimp's importers are driven out of memory or past the end of a buffer),
//   3. imports with ValidateDataStructure | FindInvalidData | FindDegenerates | SortByPType | Triangulate |
//      JoinIdenticalVertices, with AI_CONFIG_PP_SBP_REMOVE = points | lines,
//   4. rejects a null scene, AI_SCENE_FLAGS_INCOMPLETE, zero meshes or triangles, any non-finite vertex, a
//      degenerate bounding box and an absurdly large one; AI_SCENE_FLAGS_VALIDATION_WARNING is recorded in
//      MeshLoadInfo::warnings.
// Every error is a Status whose message starts with the file path. The pre-screen and assimp's checks keep
// malformed files from crashing the process in every case we test and fuzz; they cannot prove the importers
// memory-safe (reliability.md: the known crashes are inside the importers), so for untrusted files set
// MeshLoadOptions::isolate (G1): the parse then runs in a child process with memory and time limits.
//
// The result is one Mesh in metres: all meshes of the scene, with their node transforms applied, merged.
// Colours: the mesh's own vertex colours, else the material's diffuse colour (glTF: base colour factor),
// else light grey. Textures: the first material's diffuse (glTF: base colour) texture, read with OpenCV
// relative to the file's folder or from the GLB's embedded image, becomes Mesh::texture + Mesh::uvs when every
// mesh uses that one texture; vertex colours are then sampled from it too (so renderers and descriptors that
// read colours per vertex see the texture). Meshes with several different textures keep baked vertex colours
// only. A texture the material names that cannot be used (missing, an empty file, undecodable, over
// max_texture_pixels, or named for a mesh without texture coordinates) is, by MeshLoadOptions::texture_fallback,
// a warning naming the texture file (kFlatColour: the diffuse colour is used) or an error naming it (kError).
// Non-power-of-two textures are used as they are (OpenGL >= 2 samples them; the renderer mipmaps them). An
// OBJ's material library ("mtllib") that is not a file beside it is a warning (the mesh is read in the default grey).
// UVs follow the OpenGL / OBJ convention: (0, 0) is the bottom-left of the image (image row = (1 - v) * h).
//
// Thread safety: LoadMesh and SaveMeshPly are reentrant (one assimp Importer per call). Isolated loads fork;
// the child only parses and writes to a pipe, so forking from a multi-threaded process is safe as long as no
// other thread holds a lock the parser needs at that instant (malloc is fork-safe in glibc); should that ever
// happen, the deadline kills the child and the call reports a timeout.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// What LoadMesh does with a texture the material names that cannot be used (see the file comment).
enum class TextureFallback {
  kFlatColour,  // a warning (MeshLoadInfo::warnings) naming the texture; the material's diffuse colour is used
  kError,       // InvalidInput naming the mesh file and the texture
};
inline std::array<std::pair<TextureFallback, const char*>, 2> EnumNames(TextureFallback) {
  return {{{TextureFallback::kFlatColour, "flat_colour"}, {TextureFallback::kError, "error"}}};
}

/// How LoadMesh turns file units into metres.
enum class MeshUnits {
  kFixedScale,  // multiply coordinates by MeshLoadOptions::unit_scale_m
  kAuto,        // millimetres when the bounding box's largest side exceeds auto_mm_threshold file units, else
                // metres. Meant for object-scale models (YCB, BOP, household CAD): a street scene or
                // building modelled in metres would be wrongly shrunk, so do not use kAuto for those.
};

struct MeshLoadOptions {
  MeshUnits units = MeshUnits::kFixedScale;
  double unit_scale_m = 1.0;            // kFixedScale: metres per file unit (1 m, 0.001 mm, 0.0254 in)
  double auto_mm_threshold = 10.0;      // kAuto: file units; a largest side above this means millimetres
  int64_t max_file_bytes = 512ll << 20; // 512 MiB; larger files are refused before reading (G1 file-size cap)
  int64_t max_triangles = 20'000'000;   // after merging node instances
  double max_extent_m = 2000.0;         // largest bounding-box side after scaling; beyond is "absurdly large"
  double min_extent_m = 1e-5;           // 10 micrometres: a largest side below is a degenerate bounding box
  bool load_texture = true;             // read the diffuse texture (else vertex colours only)
  int64_t max_texture_pixels = 1ll << 26;  // 64 Mpixel; larger textures are unusable (texture_fallback)
  TextureFallback texture_fallback = TextureFallback::kFlatColour;

  // Process isolation (reliability.md G1): parse in a forked child with an address-space limit and a
  // wall-clock deadline, so a crash, hang or memory blow-up inside an importer becomes an error Status of this
  // call (MeshLoadInfo::isolation says which) instead of taking the caller down. Costs a fork and a copy of
  // the mesh through a pipe (~1 ms + ~1 ms per 10 MB). The child uses no threads; it is killed at the deadline.
  bool isolate = false;
  double isolate_timeout_s = 60.0;    // G1's default wall-clock limit
  int64_t isolate_memory_mb = 2560;   // child's RLIMIT_AS (OSS-Fuzz's 2.5 GB); not applied in ASan builds
  /// Tests only: a fault injected in the isolated child to prove the crash, timeout and memory paths.
  enum class IsolationFault { kNone, kCrash, kHang, kExhaustMemory };
  IsolationFault isolate_test_fault = IsolationFault::kNone;
  /// Names the bad field.
  Status Validate() const;
};

/// What LoadMesh did, for logs and provenance.
struct MeshLoadInfo {
  std::string format;                 // lower-case extension without the dot, e.g. "obj"
  double unit_scale_m = 1.0;          // scale applied to the file's coordinates
  int source_meshes = 0;              // assimp meshes merged (node instances counted once each)
  bool normals_from_file = false;     // else computed (area-weighted)
  std::string texture;                // texture file path (or "<embedded N>") when Mesh::texture is set
  std::vector<std::string> warnings;  // validation warnings, missing .mtl, unreadable textures, ignored attributes
  // With MeshLoadOptions::isolate: "ok", "error" (the loader's own rejection), "crashed" (signal),
  // "timeout" or "out_of_memory"; empty when not isolated.
  std::string isolation;
};

/// Lower-case extensions LoadMesh accepts: glb gltf obj off ply stl.
std::vector<std::string> SupportedMeshExtensions();

/// Loads, validates and merges a mesh file (see the file comment). `info` (optional) receives details.
Result<Mesh> LoadMesh(const std::string& path, const MeshLoadOptions& options = {}, MeshLoadInfo* info = nullptr);

/// LoadMesh plus CAD metadata. `id` must be snake_case ([a-z0-9_]+), `category` non-empty.
/// center_of_mass: from the closed-mesh volume when the mesh is a closed manifold with positive volume
/// (metadata "center_of_mass_method" = "closed_volume"), else the area-weighted surface centroid
/// ("surface_centroid"; scanned meshes are often open). No symmetries are assumed for real meshes.
/// Metadata: "source_file", "source_sha256", "unit_scale_m", "dimensions_m", "closed_manifold",
/// "center_of_mass_method", "volume_m3" (closed meshes only), "texture" (when textured), "load_warnings".
Result<CadModel> LoadCadModel(const std::string& path, const std::string& id, const std::string& category,
                              const MeshLoadOptions& options = {});

enum class PlyEncoding { kBinaryLittleEndian, kAscii };
/// The unit of the vertex coordinates handed to SaveMeshPly, named in the header's units comment.
enum class PlyUnits { kMetres, kMillimetres };

/// Writes `mesh` as PLY (vertices as float x y z; normals nx ny nz, colours uchar red green blue and uvs
/// float s t when present; faces as uchar-counted int lists), atomically (WriteFileAtomic). Colours are
/// quantised to 8 bits. A texture is written beside the PLY as "<stem>_texture.png" (also atomically) and
/// referenced by a "comment TextureFile" header line, which assimp and MeshLab read. Numbers are written
/// locale-independently (shortest round-trip text for ASCII). The coordinates are written as given; the
/// header comment "units: metres" or "units: millimetres" says what they are (`units`, not a scaling).
/// InvalidInput if mesh.Validate() fails.
Status SaveMeshPly(const Mesh& mesh, const std::string& path, PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian,
                   PlyUnits units = PlyUnits::kMetres);

}  // namespace perceptbench
