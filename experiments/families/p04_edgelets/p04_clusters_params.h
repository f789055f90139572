// The "p04_clusters" family's params (p04_clusters.h lists the experiment keys): the conditions of Fig. 14's
// frames, their placement bounds, the depth regions, and the detector and classifier to compare.
#pragma once

#include <vector>

#include "experiments/families/method_specs.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/runner/task_family.h"
#include "methods/p04_edgelets/depth_regions.h"

namespace perceptbench::experiments::p04 {

enum class Condition { kIsolated, kOccluded, kTouching };
/// "isolated", "occluded" or "touching".
const char* ConditionName(Condition c);

struct ClusterParams {
  P04Params scene;  // objects, distractors, training views, image size, scene and camera effects
  std::vector<Condition> conditions = {Condition::kIsolated, Condition::kOccluded, Condition::kTouching};
  int per_condition = 39;  // frames per condition: 39, the README floor (Wilson half-width <= 15 points)
  // Occluded: the target's visible fraction (Fig. 14's occluded screwdriver is about half hidden; a choice).
  double occluded_visible_min = 0.3, occluded_visible_max = 0.8;
  // Touching: the neighbour's footprint within this gap of the target's (metres; MakeTabletopScene's
  // occluder_max_gap_m), the target at least touching_visible_min visible. 2 cm: under the 3 mm foreground
  // threshold's reach no table pixel separates them in the image at 35-60 degrees down (a choice).
  double touching_gap_m = 0.02;
  double touching_visible_min = 0.9;
  // Scenes drawn per frame (each with a new neighbour) until MakeTabletopScene places it as the condition asks and
  // the cluster holds target and neighbour.
  int attempts = 20;
  ::perceptbench::p04::DepthRegionParams regions;
  double iou_threshold = 0.5;  // PASCAL's overlap for the edgelets' detection of the target
  MethodSpec detector, vfh;
};

/// The experiment file's keys into *p; errors at file:line:col naming the key.
Status ReadClusterParams(const ExperimentSpec& spec, const Registries& registries, ClusterParams* p);

}  // namespace perceptbench::experiments::p04
