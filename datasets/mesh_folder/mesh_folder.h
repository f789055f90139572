// A folder of the user's own meshes as CAD models ("bring your own data", dataset kind `mesh_folder`).
//
// Layout: mesh files (SupportedMeshExtensions(): OBJ, PLY, STL, OFF, glTF, GLB) at the top level, one model
// each, and/or one sub-folder per object holding exactly one mesh file. Other files and hidden entries
// (".git") are ignored; an optional sidecar `models.yaml` at the top level says how to read the models:
//
//   units: millimetres        # default for every model: metres (default), centimetres, millimetres, inches
//   # scale: 0.001            # or metres per file unit (not together with units)
//   up_axis: +z               # default for every model: +z (default), -z, +x, -x, +y, -y
//   textures: flat_colour     # default for every model: a texture that cannot be used (missing, empty,
//                             # undecodable, too large, or a mesh without UVs) is a warning and the flat
//                             # diffuse colour (flat_colour, default), or an error naming the texture (error)
//   models:                   # optional; keyed by the model's name (file stem, file name or sub-folder name)
//     Coffee Mug: {category: mug, units: centimetres, up_axis: +y, textures: error}
//       # per model only, BOP notation (sidecar_annotations.h): symmetries_discrete (4x4 row-major,
//       # translation in file units), symmetries_continuous ({axis, offset}), affordances (names)
//
// Names become ids: lower-case, every run of characters outside [a-z0-9] becomes one `_`, leading and
// trailing `_` dropped ("Coffee Mug (2)" -> "coffee_mug_2"; an empty result is "model"); a collision gets a
// numeric suffix "_2", "_3", ... in name order. Category defaults to the id.
//
// Model frame after loading: metres; the sidecar's up axis rotated onto +z; origin at the centre of the
// axis-aligned bounding box (the procedural library's convention, cad_library.h). The sidecar's symmetries
// are carried into that frame (CadModel::symmetries, translations in metres: T' = A T A^-1, A the scaled
// file frame -> model frame), so pose metrics (MSSD, evaluators/pose_metrics.h) see them as they do the
// procedural models'.
//
// Errors (InvalidInput / NotFound, message starting with the path): a missing or empty folder, a sub-folder
// with no or several meshes, an unreadable mesh, a malformed sidecar or unknown key (file:line:col), and a
// sidecar naming a model that is not in the folder.
// Warnings (MeshFolderModel::warning): units left at the default metres while the largest bounding-box side
// exceeds kSuspiciousExtentM (the warning names the model and the likely units), and the mesh loader's
// warnings (mesh_loader.h MeshLoadInfo::warnings: an OBJ's missing .mtl, a texture used as a flat colour),
// which the reports show in the model's row of the table "dataset_models".
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// Largest bounding-box side (metres, at the default units) above which a model's units look wrong.
inline constexpr double kSuspiciousExtentM = 5.0;

/// One model of a mesh folder and how it was read.
struct MeshFolderModel {
  CadModel model;             // id, category, mesh in metres (frame above), metadata as LoadCadModel
  std::string name;           // the name the id was mapped from (file stem or sub-folder name)
  std::string source_file;    // the mesh file read
  std::string units;          // "metres", "millimetres", ..., or "scale" when the sidecar gave a scale
  double unit_scale_m = 1.0;  // metres per file unit applied
  std::string up_axis = "+z";
  bool units_from_sidecar = false;
  double largest_extent_m = 0;  // after scaling
  std::string warning;          // empty, or the suspicious-units and load warnings, "; "-separated
  std::vector<std::string> affordances;  // the sidecar's, in its order (also model.metadata "affordances")
};

/// A loaded mesh folder, models sorted by id.
struct MeshFolder {
  std::string path;     // the folder read (resolved)
  std::string sidecar;  // the sidecar's path, empty when there is none
  std::vector<MeshFolderModel> models;
};

/// `path` itself when absolute, else `<data root>/<path>` (datasets/core/data_root.h); NotFound naming the
/// path looked for when it does not exist or is not a folder.
Result<std::string> ResolveMeshFolder(const std::string& path);

/// Maps names to unique snake_case ids (see the file comment); result[i] is the id of names[i]. `names` is
/// processed in the given order, so earlier names keep the plain id on collision.
std::vector<std::string> MapNamesToIds(const std::vector<std::string>& names);

/// Lists, reads and validates the folder (see the file comment). `path` as for ResolveMeshFolder.
Result<MeshFolder> LoadMeshFolder(const std::string& path);

}  // namespace perceptbench
