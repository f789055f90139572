#include "datasets/bop/bop_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "datasets/bop/bop_io_internal.h"
#include "datasets/core/atomic_file.h"
#include "datasets/mesh_io/mesh_loader.h"

namespace perceptbench {

namespace fs = std::filesystem;
using namespace bop_internal;

std::string BopId(int id) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%06d", id);
  return buf;
}

BopModelInfo ComputeBopModelInfo(int obj_id, const CadModel& model) {
  PB_CHECK(model.mesh != nullptr && !model.mesh->vertices.empty());
  BopModelInfo info;
  info.obj_id = obj_id;
  const Eigen::AlignedBox3f box = model.mesh->Bounds();
  info.min_m = box.min().cast<double>();
  info.size_m = (box.max() - box.min()).cast<double>();
  info.diameter_m = model.mesh->Diameter();
  info.symmetries = model.symmetries;
  return info;
}

struct BopWriter::State {
  std::string dataset_dir;
  std::string split_dir;
  std::optional<BopCameraInfo> camera;
  std::map<int, BopModelInfo> models_info;
  std::map<int, std::shared_ptr<const Mesh>> meshes;  // for bbox_obj without amodal masks
  std::map<int, std::map<int, BopImageMeta>> scenes;  // scene_id -> im_id -> meta
};

BopWriter::BopWriter(std::unique_ptr<State> state) : s_(std::move(state)) {}
BopWriter::BopWriter(BopWriter&&) noexcept = default;
BopWriter& BopWriter::operator=(BopWriter&&) noexcept = default;
BopWriter::~BopWriter() = default;

const std::string& BopWriter::dataset_dir() const { return s_->dataset_dir; }
const std::string& BopWriter::split_dir() const { return s_->split_dir; }

namespace {

bool IsPathComponent(const std::string& s) {
  return !s.empty() && s != "." && s != ".." && s.find('/') == std::string::npos;
}

// bop_toolkit misc.calc_2d_bbox over the pixels where `in(u, v)`: (x, y, x_max - x, y_max - y).
template <typename Pred>
std::array<int, 4> PixelBox(int width, int height, Pred in, int* count) {
  int x0 = width, y0 = height, x1 = -1, y1 = -1, n = 0;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (!in(u, v)) continue;
      ++n;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  *count = n;
  if (n == 0) return {-1, -1, -1, -1};
  return {x0, y0, x1 - x0, y1 - y0};
}

// Box of the model's vertices projected into the image (may extend past the image, like BOP's
// bbox_obj). -1s when no vertex is in front of the camera.
std::array<int, 4> ProjectedBox(const Mesh& mesh, const Pose& T_cam_obj, const CameraIntrinsics& K) {
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  bool any = false;
  for (const auto& p : mesh.vertices) {
    const Eigen::Vector3d c = T_cam_obj * p.cast<double>();
    if (c.z() <= 1e-9) continue;
    const Eigen::Vector2d px = K.Project(c);
    u0 = std::min(u0, px.x());
    u1 = std::max(u1, px.x());
    v0 = std::min(v0, px.y());
    v1 = std::max(v1, px.y());
    any = true;
  }
  if (!any) return {-1, -1, -1, -1};
  const int x0 = static_cast<int>(std::lround(u0)), x1 = static_cast<int>(std::lround(u1));
  const int y0 = static_cast<int>(std::lround(v0)), y1 = static_cast<int>(std::lround(v1));
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

Result<BopWriter> BopWriter::Create(const std::string& root_dir, const std::string& dataset_name,
                                    const std::string& split) {
  if (root_dir.empty()) return InvalidInput("BopWriter: root_dir is empty");
  if (!IsPathComponent(dataset_name)) return InvalidInput("BopWriter: bad dataset_name '" + dataset_name + "'");
  if (!IsPathComponent(split)) return InvalidInput("BopWriter: bad split '" + split + "'");
  auto s = std::make_unique<State>();
  s->dataset_dir = (fs::path(root_dir) / dataset_name).string();
  s->split_dir = (fs::path(s->dataset_dir) / split).string();
  std::error_code ec;
  fs::create_directories(s->split_dir, ec);
  if (ec) return IoError(s->split_dir + ": cannot create directory: " + ec.message());
  // Keep models_info and camera of an earlier run of this data set.
  const std::string info_path = s->dataset_dir + "/models/models_info.json";
  if (fs::exists(info_path)) {
    PB_ASSIGN_OR_RETURN(s->models_info, ParseModelsInfoJson(info_path));
  }
  const std::string cam_path = s->dataset_dir + "/camera.json";
  if (fs::exists(cam_path)) {
    PB_ASSIGN_OR_RETURN(BopCameraInfo cam, ParseCameraJson(cam_path));
    s->camera = cam;
  }
  return BopWriter(std::move(s));
}

Status BopWriter::AddModels(const std::vector<CadModel>& models) {
  for (size_t i = 0; i < models.size(); ++i) PB_RETURN_IF_ERROR(AddModel(static_cast<int>(i) + 1, models[i]));
  return Status::Ok();
}

Status BopWriter::AddModel(int obj_id, const CadModel& model) {
  if (obj_id < 1 || obj_id > 999999) return InvalidInput("BopWriter: obj_id " + std::to_string(obj_id) + " out of range");
  if (model.mesh == nullptr) return InvalidInput("BopWriter: model '" + model.id + "' has no mesh");
  PB_RETURN_IF_ERROR(model.mesh->Validate().WithContext("model '" + model.id + "'"));
  const std::string path = s_->dataset_dir + "/models/obj_" + BopId(obj_id) + ".ply";
  // BOP models are in millimetres (datasets/mesh_io's SaveMeshPly writes the mesh as given).
  Mesh mm = *model.mesh;
  for (auto& v : mm.vertices) v *= 1000.0f;
  PB_RETURN_IF_ERROR(SaveMeshPly(mm, path, PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres));
  s_->models_info[obj_id] = ComputeBopModelInfo(obj_id, model);
  s_->meshes[obj_id] = model.mesh;
  return Status::Ok();
}

void BopWriter::SetCamera(const BopCameraInfo& camera) { s_->camera = camera; }

Status BopWriter::AddFrame(int scene_id, int im_id, const RenderedView& view,
                           const std::vector<ObjectGroundTruth>& gts, double depth_scale_mm,
                           const std::vector<MaskImage>* amodal_masks) {
  const std::string where = "BOP scene " + std::to_string(scene_id) + " image " + std::to_string(im_id);
  if (scene_id < 0 || scene_id > 999999 || im_id < 0 || im_id > 999999) {
    return InvalidInput(where + ": scene_id and im_id must be in [0, 999999]");
  }
  if (!(depth_scale_mm > 0) || !std::isfinite(depth_scale_mm)) {
    return InvalidInput(where + ": depth_scale_mm must be positive");
  }
  const int W = view.intrinsics.width, H = view.intrinsics.height;
  if (view.depth.width != W || view.depth.height != H || view.depth.channels != 1) {
    return InvalidInput(where + ": depth image is " + std::to_string(view.depth.width) + "x" +
                        std::to_string(view.depth.height) + ", intrinsics say " + std::to_string(W) + "x" +
                        std::to_string(H));
  }
  if (!view.rgb.empty() && (view.rgb.width != W || view.rgb.height != H || view.rgb.channels != 3)) {
    return InvalidInput(where + ": rgb image size does not match the depth image");
  }
  if (!view.mask.empty() && (view.mask.width != W || view.mask.height != H || view.mask.channels != 1)) {
    return InvalidInput(where + ": mask size does not match the depth image");
  }
  if (amodal_masks != nullptr) {
    if (amodal_masks->size() != gts.size()) {
      return InvalidInput(where + ": " + std::to_string(amodal_masks->size()) + " amodal masks for " +
                          std::to_string(gts.size()) + " objects");
    }
    for (const auto& m : *amodal_masks) {
      if (m.width != W || m.height != H || m.channels != 1) {
        return InvalidInput(where + ": amodal mask size does not match the depth image");
      }
    }
  }
  for (const auto& g : gts) {
    if (g.obj_id < 1) return InvalidInput(where + ": object '" + g.model_id + "' has obj_id " + std::to_string(g.obj_id));
    if (!s_->models_info.empty() && s_->models_info.count(g.obj_id) == 0) {
      return InvalidInput(where + ": obj_id " + std::to_string(g.obj_id) + " was not added with AddModels");
    }
  }

  // First touch of a scene: keep the entries an earlier run wrote.
  auto scene_it = s_->scenes.find(scene_id);
  const std::string scene_dir = s_->split_dir + "/" + BopId(scene_id);
  if (scene_it == s_->scenes.end()) {
    std::map<int, BopImageMeta> existing;
    if (fs::exists(scene_dir + "/scene_camera.json") && fs::exists(scene_dir + "/scene_gt.json")) {
      PB_ASSIGN_OR_RETURN(existing, ParseSceneFiles(scene_dir, s_->camera ? &*s_->camera : nullptr));
    }
    scene_it = s_->scenes.emplace(scene_id, std::move(existing)).first;
  }

  const std::string im = BopId(im_id);
  PB_RETURN_IF_ERROR(WriteDepthPng(scene_dir + "/depth/" + im + ".png", view.depth, depth_scale_mm));
  if (!view.rgb.empty()) PB_RETURN_IF_ERROR(WriteRgbPng(scene_dir + "/rgb/" + im + ".png", view.rgb));

  BopImageMeta meta;
  meta.im_id = im_id;
  meta.intrinsics = view.intrinsics;
  meta.depth_scale = depth_scale_mm;
  meta.T_world_cam = view.T_world_cam;
  auto has_depth = [&](int u, int v) {
    const float d = view.depth.data[size_t(v) * W + u];
    return d > 0 && std::isfinite(d);
  };
  for (size_t k = 0; k < gts.size(); ++k) {
    const ObjectGroundTruth& g = gts[k];
    const std::string gt_name = im + "_" + BopId(static_cast<int>(k));
    BopGtInfo info;
    int visib_no_depth = 0;
    if (!view.mask.empty()) {
      const uint16_t id = g.instance_id;
      info.bbox_visib = PixelBox(
          W, H, [&](int u, int v) { return view.mask.data[size_t(v) * W + u] == id; }, &info.px_count_visib);
      PixelBox(
          W, H, [&](int u, int v) { return view.mask.data[size_t(v) * W + u] == id && !has_depth(u, v); },
          &visib_no_depth);
      PB_RETURN_IF_ERROR(WriteMaskPng(scene_dir + "/mask_visib/" + gt_name + ".png", view.mask, id));
    } else {
      info.px_count_visib = g.px_count_visib;
    }
    if (amodal_masks != nullptr) {
      const MaskImage& am = (*amodal_masks)[k];
      info.bbox_obj = PixelBox(
          W, H, [&](int u, int v) { return am.data[size_t(v) * W + u] != 0; }, &info.px_count_all);
      PixelBox(
          W, H, [&](int u, int v) { return am.data[size_t(v) * W + u] != 0 && has_depth(u, v); },
          &info.px_count_valid);
      PB_RETURN_IF_ERROR(WriteMaskPng(scene_dir + "/mask/" + gt_name + ".png", am, -1));
    } else {
      info.px_count_all = g.px_count_all;
      info.px_count_valid = std::max(0, g.px_count_all - visib_no_depth);
      const auto mesh = s_->meshes.find(g.obj_id);
      if (mesh != s_->meshes.end()) info.bbox_obj = ProjectedBox(*mesh->second, g.T_cam_obj, view.intrinsics);
    }
    info.visib_fract = info.px_count_all > 0 ? double(info.px_count_visib) / info.px_count_all : 0.0;
    meta.gt.push_back({g.obj_id, g.T_cam_obj});
    meta.gt_info.push_back(info);
  }
  scene_it->second[im_id] = std::move(meta);
  if (!s_->camera) {
    BopCameraInfo cam;
    cam.intrinsics = view.intrinsics;
    cam.depth_scale = depth_scale_mm;
    s_->camera = cam;
  }
  return Status::Ok();
}

Status BopWriter::Finish() {
  if (s_->camera) PB_RETURN_IF_ERROR(WriteFileAtomic(s_->dataset_dir + "/camera.json", CameraJson(*s_->camera)));
  if (!s_->models_info.empty()) {
    PB_RETURN_IF_ERROR(
        WriteFileAtomic(s_->dataset_dir + "/models/models_info.json", ModelsInfoJson(s_->models_info)));
  }
  for (const auto& [scene_id, images] : s_->scenes) {
    const std::string dir = s_->split_dir + "/" + BopId(scene_id);
    PB_RETURN_IF_ERROR(WriteFileAtomic(dir + "/scene_camera.json", SceneCameraJson(images)));
    PB_RETURN_IF_ERROR(WriteFileAtomic(dir + "/scene_gt.json", SceneGtJson(images)));
    // gt_info only when every image has one entry per gt (an image merged from an older run
    // without scene_gt_info.json has none).
    bool complete = true;
    for (const auto& [im, m] : images) complete = complete && m.gt_info.size() == m.gt.size();
    if (complete) PB_RETURN_IF_ERROR(WriteFileAtomic(dir + "/scene_gt_info.json", SceneGtInfoJson(images)));
  }
  return Status::Ok();
}

}  // namespace perceptbench
