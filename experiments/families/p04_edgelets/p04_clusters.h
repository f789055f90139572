// Task family "p04_clusters" (paper p04, Sec. IV-D and Fig. 14): depth background subtraction gives the clusters of
// a table-top frame; the edgelet detector searches each cluster's box (methods/p04_edgelets/depth_regions.h) and
// poses its detections from the matched view's cloud, while VFH (a registered classifier, pcl_vfh_nn) names the
// target's cluster from its points. Each trial is one rendered frame whose target stands
//   isolated  alone on the table;
//   occluded  behind a neighbour (MakeTabletopScene's occluder, placed within occluder_max_gap_m in front of it)
//             that leaves clusters.occluded_visible of it visible;
//   touching  beside a neighbour placed as an occluder but only clusters.touching_gap_m in front, leaving at least
//             clusters.touching_visible_min of it visible, and in one depth cluster with it (a scene whose cluster
//             does not hold both is redrawn, up to clusters.attempts times).
// The neighbours are untrained distractor categories. Rows: one per (trial, method): VFH top-1 right or wrong and
// its histogram mismatch (the nearest training view's distance), the edgelets' detection of the target (its label at
// IoU >= iou_threshold with the target's visible box), and both poses' errors against the truth (VFH: the nearest
// view's pose moved to the cluster's centroid, as pcl_vfh_nn_pose; edgelets: PoseFromMatch then the view's pose).
//
// Experiment keys (besides the common ones):
//   objects, distractors, training, images: {width, height}, scene, camera_effects   as p04_edgelet_detection
//   clusters: {conditions: [isolated, occluded, touching], per_condition, occluded_visible: [min, max],
//              touching_gap_m, touching_visible_min, attempts}
//   depth_regions: {foreground_m, min_area_px, margin_px}                 DepthRegionParams
//   evaluation: {iou_threshold}
//   methods: [{name: p04_edgelets, ...}, {name: pcl_vfh_nn, ...}]          one detector and one classifier
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP04Clusters(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
