// Internals of the "p04_edgelet_detection" family (p04_detection.h): its params, its row schema and its report,
// shared by the planner (p04_detection.cpp), the params reader (p04_params.cpp) and the report
// (p04_aggregate.cpp).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "datasets/scenes/tabletop.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/p04_edgelets/p04_boxes.h"
#include "experiments/families/p04_edgelets/p04_osd.h"
#include "experiments/families/p04_edgelets/p04_scenes.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/api/object_detector_2d.h"
#include "renderers/sensors/camera_effects.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench {
struct Registries;
}

namespace perceptbench::experiments::p04 {

/// Variants of a distractor category the images and clips draw from (0 = nominal; a choice giving ten shapes per
/// category). A scene holds each (category, variant) at most once.
inline constexpr int kDistractorVariants = 10;

/// Paper p04, Fig. 5: training views per object (786 in all), by CAD category.
int PaperViewCount(const std::string& object);

struct P04Params {
  std::vector<std::string> objects;      // CAD categories the detectors learn and the images hold (targets)
  std::vector<std::string> distractors;  // CAD categories of the untrained clutter objects
  // ---- training views (paper Sec. IV: "coarsely sampled around the viewing hemisphere") ----
  ViewSamplingParams views;       // kind hemisphere; count per object unless paper_view_counts
  bool paper_view_counts = false;  // Fig. 5's count per object (PaperViewCount) instead of views.count
  // Pixels kept around the object's mask in a training crop: the silhouette edge stays inside the crop with a
  // few pixels of background for gradient-based edges (a choice; the paper does not say how views are cut).
  int crop_margin_px = 4;
  // The test images' camera effects (blur, noise) on the training crops too, seeded per view (the paper's
  // views are images of the same camera). Off by default: on p04 validation images (seed 1001, 16 images,
  // 20 views per object, p04_edgelets at eps 0.0628) the mean detection rate at 1 FPPI was 0.167 / 0.183
  // with them (bin_margin 0.25 / 0) against 0.256 / 0.192 without.
  bool view_camera_effects = false;
  // ---- test images (Sec. IV-A: 100 images, 1-4 objects, 0.5-1.2 m, clutter and occlusion) ----
  int images = 100;
  int width = 640, height = 480;  // Kinect v1 RGB (the paper gives no resolution)
  int targets_min = 1, targets_max = 4;
  int distractors_min = 0, distractors_max = 3;
  TabletopSceneParams scene;    // table, placement, occluders of target 0, robot-head cameras
  CameraEffectsParams effects;  // blur and sensor noise on each test image, seeded per image
  // A target whose visible fraction is below this is "difficult" (ignored: neither a miss nor a hit, VOC
  // semantics): under ~10 % visible no part-based detector can be asked to find it (a choice).
  double ignore_visible_below = 0.1;
  double iou_threshold = 0.5;  // PASCAL overlap criterion (the paper: "PASCAL"; VOC's 0.5)
  // The FPPI values at which the report gives each object's detection rate (Fig. 7 has no printed points).
  std::vector<double> fppi_points = {0.1, 0.5, 1.0};
  // Canny thresholds (grey levels) of the edge map behind the clutter share (Fig. 11's "edge pixels"): the
  // 1:3 ratio of Canny's recommendation at a level that keeps shading edges of the textureless tools.
  double canny_low = 40.0, canny_high = 120.0;
  // Pictures (artifacts) of the first `picture_images` images per method: truth boxes and the method's
  // `picture_detections` highest-scoring boxes.
  int picture_images = 0;
  int picture_detections = 5;
  // Recall diagnostics of p04_edgelets methods per image (p04_recall_stages.cpp): a second, traced search.
  bool recall_stages = false;
  // Selection of an operating point among the methods (a validation file): the table operating_point ranks
  // them by the mean over objects of the detection rate at this FPPI (one of fppi_points) and marks the best.
  std::optional<double> select_at_fppi;
  std::vector<MethodSpec> methods;  // registered ObjectDetector2d methods
  // Real scenes instead of rendered images (`osd:`, p04_osd.h): objects = {kOsdObjectLabel}, one trial per test
  // scene; the keys of the rendered images (objects, distractors, images, scene, camera_effects) are then errors.
  std::optional<P04OsdData> osd;
};

/// Reads and validates the family's keys; every method is created once so a bad param fails before any work.
/// Errors name file:line:col.
Status ReadP04Params(const ExperimentSpec& spec, const Registries& registries, P04Params* p);

/// The keys the p04_edgelet_timing family shares with this one: objects, distractors, training, images.width /
/// height, scene, camera_effects (with the same defaults). Errors name file:line:col.
Status ReadP04SceneKeys(const ConfigNode& root, P04Params* p);

/// Every column of the family's rows.
struct P04Rows {
  P04Rows();
  kit::RowSchema schema;
  kit::LabelField method_name, truth, detections, picture;
  kit::ValueField targets, ignored, distractors, num_detections, true_positives, false_positives, clutter_share,
      distance_m, min_visible_fraction;
  kit::TimingField detect;
  kit::KeyedField<kit::TimingField> stage;  // "stage.<name>": the method's own stage times
  kit::KeyedField<kit::ValueField> recall;  // "recall.<stage>/<object>": recall diagnostics (recall_stages)
};
const P04Rows& Rows();

/// One scored target of a test image: its object, mesh and pose in the camera frame.
struct TargetPlacement {
  std::string object;
  std::shared_ptr<const Mesh> mesh;
  Pose T_cam_obj;
};

/// The recall diagnostics of one image for `detector` when it is a p04_edgelets detector (else nothing): per
/// target object the stages of methods/p04_edgelets/recall_stages.h into the row's "recall.<stage>/<object>"
/// values. `placements` by view sample id; view_k: the intrinsics the views were rendered with (uncropped).
Status RecordRecallStages(const ObjectDetector2d& detector, const Sample& image,
                          const std::vector<TargetPlacement>& targets,
                          const std::map<std::string, ViewPlacement>& placements, const CameraIntrinsics& view_k,
                          reports::ResultRow* row);
/// The table recall_stages: per method and object the stage counts summed over the images.
reports::Table RecallStagesTable(const std::vector<reports::ResultRow>& rows, const P04Params& p);

/// Every metric name AggregateP04Rows reports.
std::vector<std::string> P04MetricNames(const P04Params& p);

/// Per method and object: AP (VOC), detection rate at the FPPI points and its mean over the objects, the
/// FPPI-vs-detection-rate curves (Fig. 7), time per frame; recall against the visible fraction; with
/// select_at_fppi, the methods ranked by their mean rate there (table operating_point).
Status AggregateP04Rows(const std::vector<reports::ResultRow>& rows, const P04Params& p,
                        reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p04
