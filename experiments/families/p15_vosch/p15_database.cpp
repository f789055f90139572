#include "experiments/families/p15_vosch/p15_database.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "datasets/core/data_root.h"
#include "datasets/core/rng.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/procedural/mesh_ops.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/spec_readers.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/sensors/kinect_rgb_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments::p15 {
namespace {

bool IsPermutation(const std::string& p) {
  std::string s = p;
  std::sort(s.begin(), s.end());
  return s == "bgr" && p != "rgb";
}

// "YcbMustardBottle" -> "ycb_mustard_bottle".
std::string SnakeCase(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (std::isalnum(static_cast<unsigned char>(c))) {
      out += c;
    } else {
      out += '_';
    }
  }
  return out;
}

int Channel(char c) { return c == 'r' ? 0 : c == 'g' ? 1 : 2; }

Mesh Permuted(const Mesh& base, const std::string& perm) {
  Mesh m = base;
  for (auto& c : m.colors) c = Eigen::Vector3f(c[Channel(perm[0])], c[Channel(perm[1])], c[Channel(perm[2])]);
  if (base.texture) {
    auto tex = std::make_shared<RgbImage>(*base.texture);
    for (int v = 0; v < tex->height; ++v) {
      for (int u = 0; u < tex->width; ++u) {
        const uint8_t old[3] = {base.texture->at(u, v, 0), base.texture->at(u, v, 1), base.texture->at(u, v, 2)};
        for (int k = 0; k < 3; ++k) tex->at(u, v, k) = old[Channel(perm[k])];
      }
    }
    m.texture = tex;
  }
  return m;
}

// The object sources of `node`: procedural and ycb, or (kind mesh_folder) the user's folder.
Status ReadDatabaseSources(const ConfigNode& node, DatabaseSpec* spec) {
  if (node.Has("kind")) {
    std::string kind;
    PB_RETURN_IF_ERROR(node.Read("kind", &kind));
    if (kind != "mesh_folder") {
      return node.Child("kind").value().Error("expected mesh_folder (or no kind: procedural and ycb objects), got '" +
                                              kind + "'");
    }
    PB_ASSIGN_OR_RETURN(spec->folder, kit::ReadMeshFolderDataset(node));
    for (const MeshFolderModel& m : spec->folder->models) spec->ids.push_back(m.model.id);
    return Status::Ok();
  }
  if (auto procedural = node.OptionalChild("procedural")) {
    PB_ASSIGN_OR_RETURN(ConfigNode categories, procedural->Child("categories"));
    PB_ASSIGN_OR_RETURN(spec->procedural_categories, ReadCategories(categories));
    PB_RETURN_IF_ERROR(procedural->Read("variants", &spec->procedural_variants, 1, 100));
  }
  if (auto ycb = node.OptionalChild("ycb")) {
    PB_ASSIGN_OR_RETURN(spec->ycb, ReadDataFolderNames(*ycb, "ycb"));
  }
  for (const auto& c : spec->procedural_categories) {
    for (int v = 0; v < spec->procedural_variants; ++v) spec->ids.push_back(procedural::CadModelId(c, v));
  }
  for (const auto& y : spec->ycb) spec->ids.push_back(SnakeCase(y));
  return Status::Ok();
}

}  // namespace

Status ReadDatabaseSpec(const ConfigNode& node, DatabaseSpec* spec) {
  PB_RETURN_IF_ERROR(ReadDatabaseSources(node, spec));
  std::set<std::string> ids(spec->ids.begin(), spec->ids.end());
  if (auto lookalikes = node.OptionalChild("lookalikes")) {
    PB_ASSIGN_OR_RETURN(auto items, lookalikes->Elements());
    for (const auto& item : items) {
      LookalikeSpec l;
      PB_ASSIGN_OR_RETURN(ConfigNode base, item.Child("base"));
      PB_ASSIGN_OR_RETURN(l.base, base.AsString());
      PB_ASSIGN_OR_RETURN(ConfigNode perm, item.Child("permutation"));
      PB_ASSIGN_OR_RETURN(l.permutation, perm.AsString());
      if (!ids.count(l.base)) return base.Error("unknown base object '" + l.base + "' (list it before its look-alike)");
      if (!IsPermutation(l.permutation)) return perm.Error("expected a permutation of rgb other than rgb, e.g. gbr");
      const std::string id = l.base + "_" + l.permutation;
      if (!ids.insert(id).second) return item.Error("look-alike '" + id + "' listed twice");
      spec->lookalikes.push_back(l);
      spec->ids.push_back(id);
    }
  }
  if (ids.size() < 2) return node.Error("the database needs at least two objects");
  return Status::Ok();
}

Result<std::vector<DatabaseObject>> BuildDatabase(const DatabaseSpec& spec, uint64_t seed, std::vector<std::string>* notes) {
  std::vector<DatabaseObject> out;
  for (const auto& c : spec.procedural_categories) {
    for (int v = 0; v < spec.procedural_variants; ++v) {
      PB_ASSIGN_OR_RETURN(CadModel model, procedural::MakeCadModel(c, v, seed));
      out.push_back({model.id, "procedural:" + c + ":" + std::to_string(v), model.mesh});
    }
  }
  const auto ycb = spec.ycb.empty() ? Result<std::string>(std::string()) : FindDataPath("ycb");
  for (const auto& name : spec.ycb) {
    if (!ycb.ok()) {
      if (notes) notes->push_back("left out " + name + ": real data absent: " + ycb.status().message());
      continue;
    }
    const std::string path = *ycb + "/" + name + "/textured_simple_reoriented.obj";
    if (!std::filesystem::is_regular_file(path)) return IoError("missing input: " + path + " does not exist");
    PB_ASSIGN_OR_RETURN(Mesh mesh, LoadMesh(path));
    procedural::CenterOnBounds(mesh);
    out.push_back({SnakeCase(name), "ycb:" + name, std::make_shared<const Mesh>(std::move(mesh))});
  }
  if (spec.folder) {
    for (const MeshFolderModel& m : spec.folder->models) out.push_back({m.model.id, "mesh_folder:" + m.name, m.model.mesh});
  }
  for (const auto& l : spec.lookalikes) {
    auto base = std::find_if(out.begin(), out.end(), [&](const DatabaseObject& o) { return o.id == l.base; });
    if (base == out.end()) {
      if (notes) notes->push_back("left out look-alike " + l.base + "_" + l.permutation + ": its base is absent");
      continue;
    }
    const auto mesh = std::make_shared<const Mesh>(Permuted(*base->mesh, l.permutation));
    out.push_back({l.base + "_" + l.permutation, "lookalike:" + l.base + ":" + l.permutation, mesh});
  }
  return out;
}

int TurntableSpec::ViewCount() const { return static_cast<int>(std::ceil(360.0 / step_deg - 1e-9)); }

Status TurntableSpec::Validate() const {
  if (!(step_deg > 0 && step_deg <= 360)) return InvalidInput("turntable.step_deg must be in (0, 360]");
  if (!(std::abs(elevation_deg) < 90)) return InvalidInput("turntable.elevation_deg must be in (-90, 90)");
  if (!(radius_m > 0.05)) return InvalidInput("turntable.radius_m must exceed 0.05 m");
  if (noise != "kinect" && noise != "none") return InvalidInput("turntable.noise must be kinect or none");
  if (rgb_noise != "kinect" && rgb_noise != "none") return InvalidInput("turntable.rgb_noise must be kinect or none");
  return Status::Ok();
}

Status ReadTurntableSpec(const ConfigNode& node, TurntableSpec* spec) {
  PB_RETURN_IF_ERROR(node.Read("step_deg", &spec->step_deg, 1.0, 360.0));
  PB_RETURN_IF_ERROR(node.Read("elevation_deg", &spec->elevation_deg, -89.0, 89.0));
  PB_RETURN_IF_ERROR(node.Read("radius_m", &spec->radius_m, 0.1, 10.0));
  PB_RETURN_IF_ERROR(node.Read("width", &spec->width, 16, 4096));
  PB_RETURN_IF_ERROR(node.Read("height", &spec->height, 16, 4096));
  PB_RETURN_IF_ERROR(node.Read("noise", &spec->noise));
  PB_RETURN_IF_ERROR(node.Read("rgb_noise", &spec->rgb_noise));
  const Status s = spec->Validate();
  return s.ok() ? s : node.Error(s.message());
}

Result<Cloud::Ptr> RenderTurntableView(WorkerContext& context, const DatabaseObject& object, const TurntableSpec& spec,
                                       int view, uint64_t seed, const std::string& stream_id) {
  ViewSamplingParams views;
  views.kind = ViewKind::kTurntable;
  views.step_deg = spec.step_deg;
  views.elevation_deg = spec.elevation_deg;
  views.radius_m = spec.radius_m;
  PB_ASSIGN_OR_RETURN(std::vector<Pose> poses, SampleViews(views));
  if (view < 0 || view >= static_cast<int>(poses.size())) return InvalidInput("turntable view out of range");
  RenderOptions options;
  options.normals = spec.noise == "kinect";
  options.mask = false;
  PB_ASSIGN_OR_RETURN(RenderedView rendered,
                      context.RenderCached(object.id, *object.mesh, CameraIntrinsics::KinectV1(spec.width, spec.height),
                                           poses[view], options));
  if (spec.noise == "kinect") {
    PB_ASSIGN_OR_RETURN(rendered, ApplyKinectNoise(rendered, KinectNoiseParams{}, StreamSeed(seed, stream_id, "kinect_noise")));
  }
  if (spec.rgb_noise == "kinect") {
    PB_ASSIGN_OR_RETURN(rendered.rgb,
                        ApplyKinectRgbNoise(rendered.rgb, KinectRgbParams{}, StreamSeed(seed, stream_id, "kinect_rgb_noise")));
  }
  Cloud organized;
  ToOrganizedCloud(rendered, &organized);
  auto cloud = std::make_shared<Cloud>();
  for (const auto& p : organized.points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) cloud->push_back(p);
  }
  cloud->width = cloud->size();
  cloud->height = 1;
  cloud->is_dense = true;
  return cloud;
}

void ApplyLightColour(const float colour[3], float intensity, RgbImage* rgb) {
  for (size_t i = 0; i < rgb->data.size(); ++i) {
    const float v = rgb->data[i] * colour[i % 3] * intensity;
    rgb->data[i] = static_cast<uint8_t>(std::clamp(std::lround(v), 0l, 255l));
  }
}

}  // namespace perceptbench::experiments::p15
