// Dataset kind "bop" of the "p01_tabletop_recognition" family: the recognition protocol on the images
// of a BOP data set (LM, LM-O, YCB-V, T-LESS, ... or one our BopWriter wrote). Models: models/obj_*.ply
// (mm -> m) with models_info.json symmetries; trials: the selected images of the split, each scored
// like a rendered scene (segmentation, clusters matched to the ground-truth instances by their visible
// masks, every instance of the model set recognised by every method).
//
//   dataset: {kind: bop, path: <data set folder>, split: test, objects: [1, 5], scene_ids: [2],
//             image_step: 1, max_images_per_scene: 0}
//   scenes: {min_in_frame_fraction, min_visible_px}    optional, as for rendered scenes
#include <algorithm>
#include <chrono>
#include <filesystem>

#include "datasets/bop/bop_models.h"
#include "datasets/core/data_root.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"

namespace perceptbench::experiments::p01 {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// `path` as given (absolute) or under the data root, opened at `split`.
Status OpenBopDataset(const ConfigNode& dataset, TabletopParams* p) {
  PB_ASSIGN_OR_RETURN(const ConfigNode path_node, dataset.Child("path"));
  PB_ASSIGN_OR_RETURN(std::string dir, path_node.AsString());
  if (fs::path(dir).is_relative()) {
    auto found = FindDataPath(dir);
    if (!found.ok()) return path_node.Error(found.status().message());
    dir = *found;
  }
  if (!fs::is_directory(dir)) return path_node.Error(dir + ": no such BOP data set folder");
  std::string split = "test";
  PB_RETURN_IF_ERROR(dataset.Read("split", &split));
  auto reader = BopReader::Open(dir, split);
  if (!reader.ok()) return (dataset.Has("split") ? dataset.Child("split").value() : path_node).Error(reader.status().message());
  p->bop.reader = std::move(reader).value();
  auto infos = p->bop.reader.ReadModelsInfo();
  if (!infos.ok()) return path_node.Error(infos.status().message());
  p->bop.infos = std::move(infos).value();
  auto camera = p->bop.reader.ReadCamera();
  if (!camera.ok()) return path_node.Error(camera.status().message() + " (the training renders need the data set's camera)");
  p->bop.camera = camera->intrinsics;
  p->width = p->bop.camera.width;
  p->height = p->bop.camera.height;
  return Status::Ok();
}

/// A list of ids, each one of `valid` (ascending); `what` names them in the error.
Result<std::vector<int>> ReadIdList(const ConfigNode& list, const std::vector<int>& valid, const std::string& what) {
  PB_ASSIGN_OR_RETURN(const std::vector<ConfigNode> items, list.Elements());
  std::vector<int> ids;
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(const long long id, item.AsInt(0, 999999));
    if (!std::binary_search(valid.begin(), valid.end(), static_cast<int>(id))) {
      std::string names;
      for (int x : valid) names += (names.empty() ? "" : ", ") + std::to_string(x);
      return item.Error(std::to_string(id) + " is not one of the data set's " + what + " (" + names + ")");
    }
    ids.push_back(static_cast<int>(id));
  }
  if (ids.empty()) return list.Error("list at least one");
  std::sort(ids.begin(), ids.end());
  return ids;
}

/// Parses the selected scenes and lists their images (every image_step-th, at most max per scene).
Status ListBopFrames(const ConfigNode& dataset, TabletopParams* p) {
  std::vector<int> scene_ids = p->bop.reader.scene_ids();
  if (auto list = dataset.OptionalChild("scene_ids")) {
    PB_ASSIGN_OR_RETURN(scene_ids, ReadIdList(*list, p->bop.reader.scene_ids(), "scene ids"));
  }
  int step = 1, max_per_scene = 0;
  PB_RETURN_IF_ERROR(dataset.Read("image_step", &step, 1, 1000000));
  PB_RETURN_IF_ERROR(dataset.Read("max_images_per_scene", &max_per_scene, 0, 1000000));
  for (int scene_id : scene_ids) {
    auto scene = p->bop.reader.ReadScene(scene_id);
    if (!scene.ok()) return dataset.Child("path").value().Error(scene.status().message());
    int taken = 0, seen = 0;
    for (const auto& [im_id, meta] : scene->images) {
      if (seen++ % step != 0) continue;
      if (max_per_scene > 0 && taken == max_per_scene) break;
      BopFrameRef ref{scene_id, im_id, 0};
      for (const BopGtInstance& g : meta.gt) {
        ref.objects += std::binary_search(p->bop.obj_ids.begin(), p->bop.obj_ids.end(), g.obj_id);
      }
      if (ref.objects == 0) continue;  // no instance of the model set: nothing to score
      p->bop.frames.push_back(ref);
      ++taken;
    }
    p->bop.scenes[scene_id] = std::move(scene).value();
  }
  if (p->bop.frames.empty()) return dataset.Error("the selected images hold no instance of the selected objects");
  return Status::Ok();
}

/// Paints the objects' visible masks (`masks[k]` of ground-truth instance `gt_of[k]`) into the view's
/// mask as instance ids 1..n; every other pixel with depth gets n + 1 (a surface outside the model set:
/// the table, unannotated objects), pixels without depth 0.
void PaintMask(const std::vector<MaskImage>& masks, const std::vector<size_t>& gt_of, SceneDraw* d) {
  const DepthImage& depth = d->view.depth;
  const uint16_t other = static_cast<uint16_t>(gt_of.size() + 1);
  d->view.mask = MaskImage(depth.width, depth.height, 1, 0);
  for (size_t i = 0; i < depth.data.size(); ++i) {
    if (depth.data[i] > 0) d->view.mask.data[i] = other;
  }
  for (size_t k = 0; k < gt_of.size(); ++k) {
    const MaskImage& m = masks[gt_of[k]];
    for (size_t i = 0; i < m.data.size(); ++i) {
      if (m.data[i] != 0) d->view.mask.data[i] = static_cast<uint16_t>(k + 1);
    }
  }
}

/// Visible masks rendered from the ground-truth poses of the model set's instances (for data sets
/// without mask_visib/): the models occlude one another, not what else the image shows.
Result<std::vector<MaskImage>> RenderVisibleMasks(const TrialInputs& in, WorkerContext& context, const SceneDraw& d) {
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  std::vector<RenderItem> items;
  for (const ObjectInstance& o : d.scene.objects) {
    PB_ASSIGN_OR_RETURN(MeshHandle handle, context.UploadOnce(o.model_id, *FindModel(*in.models, o.model_id).model.mesh));
    items.push_back({handle, o.T_world_obj, o.instance_id});
  }
  RenderOptions options;
  options.rgb = false;
  PB_ASSIGN_OR_RETURN(const RenderedView view, renderer->Render(d.view.intrinsics, d.view.T_world_cam, items, options));
  std::vector<MaskImage> masks;
  for (const ObjectInstance& o : d.scene.objects) {
    MaskImage m(view.mask.width, view.mask.height, 1, 0);
    for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = view.mask.data[i] == o.instance_id;
    masks.push_back(std::move(m));
  }
  return masks;
}

}  // namespace

Status ReadBopDataset(const ConfigNode& dataset, TabletopParams* p) {
  PB_RETURN_IF_ERROR(OpenBopDataset(dataset, p));
  std::vector<int> all;
  for (const auto& [id, info] : p->bop.infos) all.push_back(id);
  p->bop.obj_ids = all;
  if (auto list = dataset.OptionalChild("objects")) {
    PB_ASSIGN_OR_RETURN(p->bop.obj_ids, ReadIdList(*list, all, "obj_ids (models_info.json)"));
  }
  if (p->bop.obj_ids.empty()) return dataset.Child("path").value().Error("models_info.json lists no models");
  p->noise = "none";  // the images hold the sensor's own data
  return ListBopFrames(dataset, p);
}

Status ReadBopScenes(const ConfigNode& root, TabletopParams* p) {
  if (auto scenes = root.OptionalChild("scenes")) {
    PB_RETURN_IF_ERROR(scenes->Read("min_in_frame_fraction", &p->min_in_frame_fraction, 0.0, 1.0));
    PB_RETURN_IF_ERROR(scenes->Read("min_visible_px", &p->min_visible_px, -1, 10000000));
  }
  if (p->min_visible_px < 0) p->min_visible_px = p->segmentation.min_cluster_points;
  if (root.Has("camera")) {
    return root.Child("camera").value().Error("not used with dataset kind bop: camera.json and scene_camera.json give the camera");
  }
  if (p->noise != "none") {
    return root.Child("noise").value().Error("dataset kind bop reads the sensor's own depth: noise model must be none");
  }
  if (!p->affordance_labels.empty()) {
    return root.Child("affordance_labels").value().Error("not available with dataset kind bop (no table normal for the true stable pose)");
  }
  return Status::Ok();
}

Result<std::vector<CadModel>> LoadBopModelSet(const TabletopParams& p) {
  return LoadBopModels(p.bop.reader, p.bop.infos, p.bop.obj_ids);
}

CameraIntrinsics TrainingCamera(const TabletopParams& p) {
  return p.dataset_kind == "bop" ? p.bop.camera : CameraIntrinsics::KinectV1(p.width, p.height);
}

Status ReadBopFrame(const TrialPlan& trial, const TrialInputs& in, WorkerContext& context, SceneDraw* out) {
  const BopSource& bop = in.params->bop;
  const BopFrameRef& ref = bop.frames[trial.scene_index];
  const auto t0 = Clock::now();
  BopReadOptions options;
  options.masks_visib = true;
  PB_ASSIGN_OR_RETURN(BopFrame frame, bop.reader.ReadFrame(bop.scenes.at(ref.scene_id), ref.im_id, options));
  SceneDraw d;
  d.view.intrinsics = frame.meta.intrinsics;
  d.view.T_world_cam = frame.meta.T_world_cam.value_or(Pose::Identity());
  d.view.depth = std::move(frame.depth);
  d.view.rgb = std::move(frame.rgb);
  d.scene.id = trial.id;
  d.scene.T_world_cams = {d.view.T_world_cam};
  std::vector<size_t> gt_of;  // per object: its ground-truth instance
  for (size_t k = 0; k < frame.meta.gt.size(); ++k) {
    const BopGtInstance& g = frame.meta.gt[k];
    if (!std::binary_search(bop.obj_ids.begin(), bop.obj_ids.end(), g.obj_id)) continue;
    ObjectInstance o;
    o.model_id = BopModelId(g.obj_id);
    o.obj_id = g.obj_id;
    o.instance_id = static_cast<uint16_t>(d.scene.objects.size() + 1);
    o.T_world_obj = d.view.T_world_cam * g.T_cam_obj;
    d.scene.objects.push_back(o);
    gt_of.push_back(k);
  }
  if (frame.masks_visib.empty() && !gt_of.empty()) {
    PB_ASSIGN_OR_RETURN(std::vector<MaskImage> rendered, RenderVisibleMasks(in, context, d));
    for (size_t k = 0; k < gt_of.size(); ++k) gt_of[k] = k;
    PaintMask(rendered, gt_of, &d);
  } else {
    PaintMask(frame.masks_visib, gt_of, &d);  // no masks only when there are no objects
  }
  MeasureInView(in, &d);
  d.draws = 1;
  d.scene_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  *out = std::move(d);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p01
