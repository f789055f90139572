// The rendered data of paper p04's experiments, shared by the family's planners (p04_detection.cpp, Fig. 7;
// p04_timing_family.cpp, Figs. 6, 8, 10): hemisphere training views cut to their object, table-top scenes drawn from a
// camera pose with their per-object truth, and Fig. 11's edge-clutter share.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/scene.h"
#include "datasets/scenes/tabletop.h"
#include "methods/api/sample.h"
#include "renderers/renderer.h"
#include "renderers/sensors/camera_effects.h"
#include "renderers/views/image_truth.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments {
class WorkerContext;
}

namespace perceptbench::experiments::p04 {

/// A grey view background and floor: mid-grey (linear 0.2, sRGB ~124) so silhouettes of light and dark objects both
/// show an edge (a choice; the paper's views are "a plain background").
RenderOptions ViewOptions();

/// How training views are made (P04Params' training block).
struct TrainingViewSettings {
  ViewSamplingParams views;        // kind hemisphere; count per object unless paper_view_counts
  bool paper_view_counts = false;  // Fig. 5's count per object (PaperViewCount)
  int crop_margin_px = 4;          // pixels kept around the object's mask (P04Params::crop_margin_px)
  // The test images' blur and noise on each crop too, seeded per view (P04Params::view_camera_effects); none when
  // empty.
  std::optional<CameraEffectsParams> camera_effects;
};

/// Where a training view's pixels come from: its camera pose T_obj_cam and the crop's top-left pixel in the render.
struct ViewPlacement {
  Pose T_obj_cam;
  int u0 = 0, v0 = 0;
};

/// Hemisphere views of every object (variant 0 of the CAD library at `seed`, the model the images hold), each cut to
/// its mask's box plus the margin: rgb on the grey background, depth 0 off the object (the view's segmentation),
/// intrinsics of the crop; id "<object>/view_<i>", label the object. A view whose mask is empty is left out. Views are
/// rendered through the run's cache; camera effects drawn from StreamSeed(seed, id, "view_camera_effects").
/// `placements`, when not null, receives each kept view's placement by its id.
Result<std::vector<LabeledSample>> RenderTrainingViews(const std::vector<std::string>& objects,
                                                       const TrainingViewSettings& settings,
                                                       const CameraIntrinsics& intrinsics, uint64_t seed,
                                                       WorkerContext& context,
                                                       std::map<std::string, ViewPlacement>* placements = nullptr);

/// `view` cut to its mask's box plus `margin_px` (see RenderTrainingViews); nullopt when the mask is empty.
/// *u0, *v0 (when not null): the crop's top-left pixel in `view`.
std::optional<Sample> CropView(const RenderedView& view, const std::string& id, int margin_px, int* u0 = nullptr,
                               int* v0 = nullptr);

/// One rendered table-top image with every object's truth (ObjectImageTruth, in scene.objects order).
struct SceneImage {
  RenderedView view;
  std::vector<ObjectImageTruth> truth;
};

/// Renders scene.objects (models[i] at scene.objects[i]) on the table of `table_params` from T_world_cam, with the
/// per-object truth. Meshes are uploaded once per run (keys "p04/<model id>/<seed>").
Result<SceneImage> RenderSceneImage(const std::vector<CadModel>& models, const Scene& scene,
                                    const TabletopSceneParams& table_params, const Pose& T_world_cam,
                                    const CameraIntrinsics& intrinsics, uint64_t seed, WorkerContext& context);

/// Fig. 11's clutter share of an image: Canny edges (thresholds in grey levels) of its grey image off `targets`, over
/// all of its edge pixels.
Result<double> EdgeClutterShare(const RgbImage& rgb, const BinaryMask& targets, double canny_low, double canny_high);

}  // namespace perceptbench::experiments::p04
