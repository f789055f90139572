#include "datasets/mesh_folder/mesh_folder.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_root.h"
#include "datasets/mesh_folder/sidecar_annotations.h"
#include "datasets/mesh_io/mesh_loader.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSidecarName = "models.yaml";

// Unit names the sidecar accepts, metres per unit.
constexpr std::pair<const char*, double> kUnits[] = {
    {"metres", 1.0}, {"centimetres", 0.01}, {"millimetres", 0.001}, {"inches", 0.0254}};

// How one model is to be read (sidecar defaults overridden per model).
struct ModelSettings {
  std::string units = "metres";
  double scale_m = 1.0;
  bool units_given = false;
  std::string up_axis = "+z";
  TextureFallback textures = TextureFallback::kFlatColour;  // an unusable texture: flat colour or error
  std::string category;  // empty: the id
  std::vector<Symmetry> symmetries;       // file frame, translations in file units (sidecar_annotations.h)
  std::vector<std::string> affordances;
};

struct Sidecar {
  ModelSettings defaults;
  std::map<std::string, std::pair<ModelSettings, YAML::Mark>> models;  // by name as written
};

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool IsMeshFile(const fs::path& p) {
  const std::string ext = Lower(p.extension().string());
  if (ext.size() < 2) return false;
  const std::vector<std::string> supported = SupportedMeshExtensions();
  return std::find(supported.begin(), supported.end(), ext.substr(1)) != supported.end();
}

std::string Scalar(const std::string& file, const YAML::Node& node, const char* key, Status* error) {
  if (!node.IsScalar()) {
    *error = InvalidInput(SidecarAt(file, node) + key + ": expected a scalar");
    return "";
  }
  return node.as<std::string>();
}

// Reads units / scale / up_axis keys of `node` (a map) into *s, and per model (!allow_models) also category,
// symmetries_discrete, symmetries_continuous and affordances; other keys are errors except `models` where
// `allow_models`.
Status ReadSettings(const std::string& file, const YAML::Node& node, bool allow_models, ModelSettings* s) {
  if (!node.IsMap()) return InvalidInput(SidecarAt(file, node) + "expected a map");
  bool have_scale = false;
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    Status error = Status::Ok();
    const YAML::Node& value = entry.second;
    if (key == "models" && allow_models) continue;
    if (!allow_models && (key == "symmetries_discrete" || key == "symmetries_continuous")) {
      PB_RETURN_IF_ERROR(ReadSidecarSymmetries(file, value, key == "symmetries_continuous", &s->symmetries));
      continue;
    }
    if (!allow_models && key == "affordances") {
      PB_RETURN_IF_ERROR(ReadSidecarAffordances(file, value, &s->affordances));
      continue;
    }
    if (key == "units") {
      const std::string u = Lower(Scalar(file, value, "units", &error));
      PB_RETURN_IF_ERROR(error);
      const auto* it = std::find_if(std::begin(kUnits), std::end(kUnits), [&](const auto& k) { return u == k.first; });
      if (it == std::end(kUnits)) {
        return InvalidInput(SidecarAt(file, value) + "units: expected metres, centimetres, millimetres or inches, got '" + u + "'");
      }
      s->units = it->first;
      s->scale_m = it->second;
    } else if (key == "scale") {
      double v = 0;
      if (!value.IsScalar() || !YAML::convert<double>::decode(value, v) || !(v > 0) || !std::isfinite(v)) {
        return InvalidInput(SidecarAt(file, value) + "scale: expected a positive number (metres per file unit)");
      }
      s->units = "scale";
      s->scale_m = v;
      have_scale = true;
    } else if (key == "up_axis") {
      const std::string a = Lower(Scalar(file, value, "up_axis", &error));
      PB_RETURN_IF_ERROR(error);
      static const std::set<std::string> kAxes = {"+x", "-x", "+y", "-y", "+z", "-z"};
      if (!kAxes.count(a)) return InvalidInput(SidecarAt(file, value) + "up_axis: expected +x, -x, +y, -y, +z or -z, got '" + a + "'");
      s->up_axis = a;
    } else if (key == "textures") {
      const std::string t = Lower(Scalar(file, value, "textures", &error));
      PB_RETURN_IF_ERROR(error);
      if (t != "flat_colour" && t != "error") {
        return InvalidInput(SidecarAt(file, value) + "textures: expected flat_colour or error, got '" + t + "'");
      }
      s->textures = t == "error" ? TextureFallback::kError : TextureFallback::kFlatColour;
    } else if (key == "category" && !allow_models) {
      s->category = Scalar(file, value, "category", &error);
      PB_RETURN_IF_ERROR(error);
      if (s->category.empty()) return InvalidInput(SidecarAt(file, value) + "category: must not be empty");
    } else {
      return InvalidInput(SidecarAt(file, entry.first) + "unknown key '" + key + "' (expected units, scale, up_axis, textures" +
                          (allow_models ? ", models)" : ", category, symmetries_discrete, symmetries_continuous, affordances)"));
    }
    if (key == "units" || key == "scale") s->units_given = true;
  }
  if (have_scale && node["units"]) return InvalidInput(SidecarAt(file, node["scale"]) + "scale: give units or scale, not both");
  return Status::Ok();
}

Result<std::optional<Sidecar>> ParseSidecar(const std::string& file);

// The sidecar `file`, or nullopt when there is none. Errors name file:line:col.
Result<std::optional<Sidecar>> ReadSidecar(const std::string& file) {
  if (!fs::exists(file)) return std::optional<Sidecar>();
  try {
    return ParseSidecar(file);
  } catch (const YAML::Exception& e) {  // e.g. a non-scalar key
    return InvalidInput(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

Result<std::optional<Sidecar>> ParseSidecar(const std::string& file) {
  constexpr uintmax_t kMaxSidecarBytes = 1 << 20;  // 1 MiB, as experiment files (config_node.h)
  if (fs::file_size(file) > kMaxSidecarBytes) return InvalidInput(file + ": over 1 MiB, refused unread");
  PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(file));
  const YAML::Node root = YAML::Load(text);
  Sidecar sidecar;
  if (root.IsNull()) return std::optional<Sidecar>(sidecar);
  PB_RETURN_IF_ERROR(ReadSettings(file, root, /*allow_models=*/true, &sidecar.defaults));
  const YAML::Node models = root["models"];
  if (!models) return std::optional<Sidecar>(sidecar);
  if (!models.IsMap()) return InvalidInput(SidecarAt(file, models) + "models: expected a map of model name -> settings");
  for (const auto& entry : models) {
    ModelSettings s = sidecar.defaults;
    if (!entry.second.IsNull()) PB_RETURN_IF_ERROR(ReadSettings(file, entry.second, false, &s));
    sidecar.models[entry.first.as<std::string>()] = {s, entry.first.Mark()};
  }
  return std::optional<Sidecar>(sidecar);
}

// A model's name and mesh file.
struct Entry {
  std::string name;
  fs::path file;
};

// Mesh files at the top level and sub-folders holding exactly one; sorted by path. Hidden entries (".git",
// ".DS_Store") are skipped.
Result<std::vector<Entry>> ListModels(const fs::path& dir) {
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind('.', 0) != 0) paths.push_back(e.path());  // hidden entries skipped
  }
  std::sort(paths.begin(), paths.end());
  std::vector<Entry> out;
  for (const fs::path& p : paths) {
    if (fs::is_regular_file(p) && IsMeshFile(p)) out.push_back({p.stem().string(), p});
    if (!fs::is_directory(p)) continue;
    std::vector<fs::path> meshes;
    for (const auto& e : fs::directory_iterator(p)) {
      if (e.is_regular_file() && IsMeshFile(e.path())) meshes.push_back(e.path());
    }
    std::sort(meshes.begin(), meshes.end());
    if (meshes.empty()) return InvalidInput(p.string() + ": sub-folder holds no mesh file (one per object expected)");
    if (meshes.size() > 1) {
      return InvalidInput(p.string() + ": sub-folder holds " + std::to_string(meshes.size()) + " mesh files (" +
                          meshes[0].filename().string() + ", " + meshes[1].filename().string() +
                          ", ...); one per object expected");
    }
    out.push_back({p.filename().string(), meshes[0]});
  }
  if (out.empty()) {
    return InvalidInput(dir.string() + ": no mesh files (obj, ply, stl, off, gltf, glb) at the top level or in sub-folders");
  }
  return out;
}

// Rotation taking the named up axis onto +z (a proper rotation; x stays x where it can).
Eigen::Matrix3f UpToZ(const std::string& up) {
  const float kHalfPi = static_cast<float>(M_PI / 2);
  if (up == "+y") return Eigen::AngleAxisf(kHalfPi, Eigen::Vector3f::UnitX()).toRotationMatrix();
  if (up == "-y") return Eigen::AngleAxisf(-kHalfPi, Eigen::Vector3f::UnitX()).toRotationMatrix();
  if (up == "+x") return Eigen::AngleAxisf(-kHalfPi, Eigen::Vector3f::UnitY()).toRotationMatrix();
  if (up == "-x") return Eigen::AngleAxisf(kHalfPi, Eigen::Vector3f::UnitY()).toRotationMatrix();
  if (up == "-z") return Eigen::AngleAxisf(2 * kHalfPi, Eigen::Vector3f::UnitX()).toRotationMatrix();
  return Eigen::Matrix3f::Identity();
}

// Rotates the up axis onto +z and moves the bounding-box centre to the origin. Returns that motion A
// (metres, the scaled file frame -> the loaded model frame).
Eigen::Isometry3d ToModelFrame(const std::string& up_axis, CadModel* model) {
  auto mesh = std::make_shared<Mesh>(*model->mesh);
  const Eigen::Matrix3f R = UpToZ(up_axis);
  for (auto& v : mesh->vertices) v = R * v;
  for (auto& n : mesh->normals) n = R * n;
  const Eigen::Vector3f centre = mesh->Bounds().center();
  for (auto& v : mesh->vertices) v -= centre;
  model->center_of_mass = R * model->center_of_mass - centre;
  const Eigen::Vector3f size = mesh->Bounds().sizes();
  char dims[96];
  std::snprintf(dims, sizeof(dims), "%.5g %.5g %.5g", size.x(), size.y(), size.z());
  model->metadata["dimensions_m"] = dims;
  model->metadata["up_axis"] = up_axis;
  model->mesh = std::move(mesh);
  Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
  A.linear() = R.cast<double>();
  A.translation() = -centre.cast<double>();
  return A;
}

// "a,b,c": the names sorted and comma-joined (the procedural library's metadata format).
std::string JoinSorted(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

// The suspicious-units warning for a model read at the default metres, or "".
std::string UnitsWarning(const MeshFolderModel& m) {
  if (m.units_from_sidecar || m.largest_extent_m <= kSuspiciousExtentM) return "";
  const double extent = m.largest_extent_m;
  const bool mm = extent / 1000.0 >= 0.05;  // a millimetre reading of at least 5 cm
  char text[512];
  std::snprintf(text, sizeof(text),
                "model '%s' (%s): largest bounding-box side is %.4g m at the default units (metres); it looks like "
                "%s (%.4g m); set 'units: %s' for it in models.yaml",
                m.model.id.c_str(), m.source_file.c_str(), extent, mm ? "millimetres" : "centimetres",
                extent * (mm ? 0.001 : 0.01), mm ? "millimetres" : "centimetres");
  return text;
}

// The sidecar's settings for one entry (its own block keyed by name or file name, else the defaults).
ModelSettings SettingsFor(const std::optional<Sidecar>& sidecar, const Entry& entry) {
  if (!sidecar) return ModelSettings{};
  for (const std::string& key : {entry.name, entry.file.filename().string()}) {
    auto it = sidecar->models.find(key);
    if (it != sidecar->models.end()) return it->second.first;
  }
  return sidecar->defaults;
}

// Every name under the sidecar's `models:` must be a model of the folder.
Status CheckSidecarNames(const std::optional<Sidecar>& sidecar, const std::string& sidecar_path,
                         const std::string& folder, const std::vector<Entry>& entries) {
  if (!sidecar) return Status::Ok();
  std::set<std::string> known;
  std::string list;
  for (const Entry& e : entries) {
    known.insert(e.name);
    known.insert(e.file.filename().string());
    list += (list.empty() ? "" : ", ") + e.name;
  }
  for (const auto& [name, value] : sidecar->models) {
    if (known.count(name)) continue;
    return InvalidInput(sidecar_path + ":" + std::to_string(value.second.line + 1) + ":" +
                        std::to_string(value.second.column + 1) + ": models: '" + name + "' is not a model in " +
                        folder + " (models there: " + list + ")");
  }
  return Status::Ok();
}

}  // namespace

Result<std::string> ResolveMeshFolder(const std::string& path) {
  if (path.empty()) return InvalidInput("mesh folder: empty path");
  std::string resolved = path;
  if (fs::path(path).is_relative()) {
    PB_ASSIGN_OR_RETURN(resolved, FindDataPath(path));
  }
  if (!fs::exists(resolved)) return NotFound(resolved + ": mesh folder does not exist");
  if (!fs::is_directory(resolved)) return InvalidInput(resolved + ": not a folder (a mesh folder is expected)");
  return resolved;
}

std::vector<std::string> MapNamesToIds(const std::vector<std::string>& names) {
  std::vector<std::string> ids;
  std::set<std::string> used;
  for (const std::string& name : names) {
    std::string id;
    for (char c : Lower(name)) {
      const bool keep = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
      if (keep) id += c;
      else if (!id.empty() && id.back() != '_') id += '_';
    }
    while (!id.empty() && id.back() == '_') id.pop_back();
    if (id.empty()) id = "model";
    std::string unique = id;
    for (int k = 2; used.count(unique); ++k) unique = id + "_" + std::to_string(k);
    used.insert(unique);
    ids.push_back(unique);
  }
  return ids;
}

Result<MeshFolder> LoadMeshFolder(const std::string& path) {
  MeshFolder folder;
  PB_ASSIGN_OR_RETURN(folder.path, ResolveMeshFolder(path));
  const fs::path dir(folder.path);
  PB_ASSIGN_OR_RETURN(const std::vector<Entry> entries, ListModels(dir));
  const std::string sidecar_path = (dir / kSidecarName).string();
  PB_ASSIGN_OR_RETURN(const std::optional<Sidecar> sidecar, ReadSidecar(sidecar_path));
  if (sidecar) folder.sidecar = sidecar_path;

  std::vector<std::string> names;
  for (const Entry& e : entries) names.push_back(e.name);
  const std::vector<std::string> ids = MapNamesToIds(names);
  PB_RETURN_IF_ERROR(CheckSidecarNames(sidecar, sidecar_path, folder.path, entries));
  for (size_t i = 0; i < entries.size(); ++i) {
    const ModelSettings settings = SettingsFor(sidecar, entries[i]);
    MeshFolderModel m;
    m.name = entries[i].name;
    m.source_file = entries[i].file.string();
    m.units = settings.units;
    m.unit_scale_m = settings.scale_m;
    m.up_axis = settings.up_axis;
    m.units_from_sidecar = settings.units_given;
    MeshLoadOptions options;
    options.unit_scale_m = settings.scale_m;
    options.isolate = true;  // user files are untrusted (mesh_loader.h, reliability.md G1)
    options.texture_fallback = settings.textures;
    const std::string category = settings.category.empty() ? ids[i] : settings.category;
    PB_ASSIGN_OR_RETURN(m.model, LoadCadModel(m.source_file, ids[i], category, options));
    const Eigen::Isometry3d file_to_model = ToModelFrame(settings.up_axis, &m.model);
    m.model.symmetries = SymmetriesToLoadedFrame(settings.symmetries, settings.scale_m, file_to_model);
    m.affordances = settings.affordances;
    if (!m.affordances.empty()) m.model.metadata["affordances"] = JoinSorted(m.affordances);
    m.largest_extent_m = m.model.mesh->Bounds().sizes().maxCoeff();
    m.warning = UnitsWarning(m);
    if (auto load = m.model.metadata.find("load_warnings"); load != m.model.metadata.end()) {
      m.warning += (m.warning.empty() ? "" : "; ") + ("model '" + m.model.id + "' (" + m.source_file + "): " + load->second);
    }
    m.model.metadata["source_name"] = m.name;
    folder.models.push_back(std::move(m));
  }
  std::sort(folder.models.begin(), folder.models.end(),
            [](const MeshFolderModel& a, const MeshFolderModel& b) { return a.model.id < b.model.id; });
  return folder;
}

}  // namespace perceptbench
