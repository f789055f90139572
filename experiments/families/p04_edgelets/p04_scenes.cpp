#include "experiments/families/p04_edgelets/p04_scenes.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/fppi_metrics.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/runner/worker_context.h"

namespace perceptbench::experiments::p04 {

RenderOptions ViewOptions() {
  RenderOptions o;
  o.background_rgb = Eigen::Vector3f::Constant(0.2f);
  return o;
}

Result<std::vector<LabeledSample>> RenderTrainingViews(const std::vector<std::string>& objects,
                                                       const TrainingViewSettings& settings,
                                                       const CameraIntrinsics& intrinsics, uint64_t seed,
                                                       WorkerContext& context,
                                                       std::map<std::string, ViewPlacement>* placements) {
  std::vector<LabeledSample> views;
  for (const std::string& object : objects) {
    PB_ASSIGN_OR_RETURN(CadModel model, procedural::MakeCadModel(object, 0, seed));
    ViewSamplingParams vp = settings.views;
    if (settings.paper_view_counts) vp.count = PaperViewCount(object);
    PB_ASSIGN_OR_RETURN(std::vector<Pose> poses, SampleViews(vp));
    for (size_t v = 0; v < poses.size(); ++v) {
      PB_RETURN_IF_ERROR(context.stop().Check("rendering training views"));
      PB_ASSIGN_OR_RETURN(RenderedView view,
                          context.RenderCached("p04/" + model.id, *model.mesh, intrinsics, poses[v], ViewOptions()));
      char id[64];
      std::snprintf(id, sizeof(id), "%s/view_%03zu", object.c_str(), v);
      ViewPlacement placement{poses[v], 0, 0};
      std::optional<Sample> crop = CropView(view, id, settings.crop_margin_px, &placement.u0, &placement.v0);
      if (!crop) continue;
      if (settings.camera_effects) {
        PB_ASSIGN_OR_RETURN(crop->rgb, ApplyCameraEffects(crop->rgb, *settings.camera_effects,
                                                          StreamSeed(seed, id, "view_camera_effects")));
      }
      if (placements != nullptr) (*placements)[id] = placement;
      views.push_back({std::move(*crop), object});
    }
  }
  return views;
}

std::optional<Sample> CropView(const RenderedView& view, const std::string& id, int margin_px, int* crop_u0,
                               int* crop_v0) {
  BinaryMask mask(view.mask.width, view.mask.height, 1, 0);
  for (size_t i = 0; i < view.mask.data.size(); ++i) mask.data[i] = view.mask.data[i] != 0;
  const PixelBox b = BoundingBox(mask);
  if (b.empty()) return std::nullopt;
  const int m = margin_px;
  const int u0 = std::max(0, b.u_min - m), v0 = std::max(0, b.v_min - m);
  const int u1 = std::min(view.rgb.width - 1, b.u_max + m), v1 = std::min(view.rgb.height - 1, b.v_max + m);
  if (crop_u0 != nullptr) *crop_u0 = u0;
  if (crop_v0 != nullptr) *crop_v0 = v0;
  Sample s;
  s.id = id;
  s.rgb = RgbImage(u1 - u0 + 1, v1 - v0 + 1, 3);
  s.depth = DepthImage(u1 - u0 + 1, v1 - v0 + 1, 1, 0.0f);
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      for (int c = 0; c < 3; ++c) s.rgb.at(u - u0, v - v0, c) = view.rgb.at(u, v, c);
      if (mask.at(u, v)) s.depth.at(u - u0, v - v0) = view.depth.at(u, v);
    }
  }
  CameraIntrinsics k = view.intrinsics;
  k.width = s.rgb.width;
  k.height = s.rgb.height;
  k.cx -= u0;
  k.cy -= v0;
  s.intrinsics = k;
  return s;
}

Result<SceneImage> RenderSceneImage(const std::vector<CadModel>& models, const Scene& scene,
                                    const TabletopSceneParams& table_params, const Pose& T_world_cam,
                                    const CameraIntrinsics& intrinsics, uint64_t seed, WorkerContext& context) {
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  std::vector<RenderItem> items;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const std::string key = "p04/" + models[i].id + "/" + std::to_string(seed);
    PB_ASSIGN_OR_RETURN(MeshHandle h, context.UploadOnce(key, *models[i].mesh));
    items.push_back({h, scene.objects[i].T_world_obj, scene.objects[i].instance_id});
  }
  const CadModel table = MakeTableModel(table_params);
  PB_ASSIGN_OR_RETURN(MeshHandle th, context.UploadOnce("p04_table/" + std::to_string(seed), *table.mesh));
  items.push_back({th, scene.supports[0].T_world_obj, scene.supports[0].instance_id});
  SceneImage out;
  PB_ASSIGN_OR_RETURN(out.view, renderer->Render(intrinsics, T_world_cam, items, ViewOptions()));
  PB_ASSIGN_OR_RETURN(out.truth, ComputeImageTruth(*renderer, intrinsics, T_world_cam, items, ViewOptions()));
  return out;
}

Result<double> EdgeClutterShare(const RgbImage& rgb, const BinaryMask& targets, double canny_low, double canny_high) {
  cv::Mat colour(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data()));
  cv::Mat grey, edges;
  cv::cvtColor(colour, grey, cv::COLOR_RGB2GRAY);
  cv::Canny(grey, edges, canny_low, canny_high);
  Image<uint8_t> edge_image(rgb.width, rgb.height, 1);
  std::copy(edges.datastart, edges.dataend, edge_image.data.begin());
  return evaluators::ClutterShare(edge_image, targets, 1);
}

}  // namespace perceptbench::experiments::p04
