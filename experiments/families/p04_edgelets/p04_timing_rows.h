// Internals of the "p04_edgelet_timing" family (p04_timing_family.h): its params, rows and report, shared by the
// planner (p04_timing_family.cpp), the params reader (p04_timing_params.cpp) and the report (p04_timing_aggregate.cpp).
#pragma once

#include <string>
#include <vector>

#include "datasets/scenes/tabletop.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/p04_edgelets/p04_scenes.h"
#include "experiments/spec/experiment_spec.h"
#include "renderers/sensors/camera_effects.h"

namespace perceptbench {
struct Registries;
}

namespace perceptbench::experiments::p04 {

enum class TimingMode { kFirstDetection, kBudget };

struct P04TimingParams {
  std::vector<std::string> objects;      // library objects, in the order they are added
  std::vector<std::string> distractors;  // clip clutter (mode budget)
  TrainingViewSettings training;
  int width = 640, height = 480;  // Kinect v1 RGB (the paper gives no resolution)
  TabletopSceneParams scene;      // table, placement, robot-head camera (p04_edgelet_detection's defaults)
  CameraEffectsParams effects;    // blur and noise on each image, seeded per image
  TimingMode mode = TimingMode::kFirstDetection;
  // ---- first_detection (Fig. 10) ----
  std::vector<std::string> targets;  // one uncluttered image each
  // ---- budget (Figs. 6, 8) ----
  // Budget 1000 / f ms per frame, the line detector included. One search per (frame, library, seed) under the
  // largest budget; a smaller budget's result is the matches accepted within it (the search's order of pairs does
  // not depend on the budget, which only ends it: SearchSettings).
  std::vector<double> frame_rates;
  int frames = 1;            // clip frames
  int clip_objects = 6;      // of `objects`, the first clip_objects (Sec. IV-B: "6 out of our 10")
  int clip_distractors = 3;  // untrained clutter objects in the clip's scene
  // Degrees the camera turns about the table over the clip (a choice: a slow pan that keeps every object in view
  // while each frame's edges move, as a hand-held or head camera's would).
  double sweep_deg = 30;
  // Figs. 9 and 11: one clip per listed object (the object and the distractors) instead of the one clip of the first
  // clip_objects objects; the frame's focus object is the clip's.
  std::vector<std::string> clip_targets;
  // Fig. 11 ("each starting with the object alone on the desktop then more objects are added"): frame i shows the
  // first round(i * clip_distractors / (frames - 1)) of the scene's distractors, the others left out of the render.
  bool add_distractors = false;
  // ---- both ----
  // Objects per library; first_detection: around the target, budget: around the frame's focus object (clip object
  // i mod clip_objects on frame i).
  std::vector<int> library_sizes;
  int seeds = 1;               // seeded searches per (image, library)
  double iou_threshold = 0.5;  // PASCAL's overlap
  double recall_level = 0.5;   // Fig. 8's read-off: "above 50 % recall"
  // A target whose visible fraction is below this is not scored (as p04_edgelet_detection's ignore_visible_below).
  double ignore_visible_below = 0.1;
  // Fig. 9's read-off: "detections found within 3 processed-frames from a previous correct detection".
  int gap_within_frames = 3;
  // Canny thresholds of Fig. 11's clutter share (as p04_edgelet_detection's evaluation.canny_low / canny_high).
  double canny_low = 40.0, canny_high = 120.0;
  // Fig. 11's claim ("can tolerate clutter increased up to 70 % of the edge pixels"): the share of frames with a
  // correct detection within the budget, over frames whose clutter share lies in [clutter_claim_low, high).
  double clutter_claim_low = 0.6, clutter_claim_high = 0.7;
  // Paper claims of the budget mode: recall >= recall_level at this frame rate with libraries of this size
  // (Sec. IV-B: 7 fps with 10 objects, 11 fps with one).
  struct RecallClaim {
    int library_size = 0;
    double frame_rate = 0;
  };
  std::vector<RecallClaim> recall_claims;
  MethodSpec method;  // p04_edgelets
};

/// Reads and validates the family's keys; the method is created once so a bad param fails before any work.
Status ReadP04TimingParams(const ExperimentSpec& spec, const Registries& registries, P04TimingParams* p);

/// Every column of the family's rows: one row per search (image, library, seed).
struct P04TimingRows {
  P04TimingRows();
  kit::RowSchema schema;
  kit::LabelField focus, library_key, truth, matches;
  kit::ValueField clutter_share, shown_distractors, library_objects, library_views, library_entries, library_mb, frame, seed, edgelets, targets, found,
      pairs_to_first, pairs_tried, budget_spent, wrong_before_first;
  kit::TimingField edgelets_ms, search_ms, search_to_first_ms;
  kit::KeyedField<kit::TimingField> match_ms;  // "match_ms.<i>": search time when match i was accepted
};
const P04TimingRows& TimingRows();

Status AggregateP04Timing(const std::vector<reports::ResultRow>& rows, const P04TimingParams& p,
                          reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p04
