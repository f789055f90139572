// Task family "p01_tabletop_recognition" (paper p01, Aldoma, Vincze, Rusu, Sec. IV-V, Table I):
// rendered table-top scenes seen by a Kinect-like camera (optional Kinect v1 noise model), the
// paper's segmentation (dominant plane removal + Euclidean clustering, methods/common/tabletop_segmentation.h),
// every cluster recognised independently by a registered PoseEstimator trained on rendered CAD
// views (42 icosahedron vertices by default), and the hidden 0-order affordances of every
// correctly recognised object retrieved from its stable poses (methods/p01_cvfh/affordances).
//
// Scores per method (tabletop_family.h TabletopParams): model right; visual = model right, BOP18 VSD
// test on the scene's depth and MSSD <= visual_mssd_fraction x diameter; correct (strict) = model right
// and MSSD <= correct_mssd_fraction x diameter (BOP19 MSSD, experiments/evaluators/pose_metrics.h);
// top-N = a strict-correct pose among the method's N hypotheses. Poses are scored under the geometric
// symmetries (the shape's, for these depth-only methods) or the declared appearance ones. Scenes: an explicit list of object counts
// (Table I), a randomized count (with Wilson 95% intervals), or an occlusion sweep over the visible
// fraction of a target object. Model sets: the procedural CAD library or YCB meshes; or a BOP data
// set's models with its own test images as the scenes.
//
// Experiment keys (besides the common ones):
//   dataset: {kind: procedural, categories: [...], variant} | {kind: ycb, objects: [...]}
//            | {kind: mesh_folder, path: FOLDER}   every model of the folder (kit/mesh_folder_dataset.h)
//            | {kind: bop, path, split, objects, scene_ids, image_step, max_images_per_scene}
//            (bop: the images of a BOP data set are the scenes, tabletop_bop.cpp; no camera, noise none,
//            scenes holds only min_in_frame_fraction and min_visible_px)
//   affordance_labels: affordances.json       relative to the experiment file
//   scenes: exactly one of {objects_per_scene: [..]}, {count, min_objects, max_objects},
//           {visible_fraction_bins: [[low, high], ..], scenes_per_bin}; plus num_occluders,
//           occluder_max_gap_m, min_gap_m, upright, resting_weighting (face_area | quasi_static:
//           how a stable resting face is drawn, datasets/scenes/resting_poses.h), max_scene_attempts, table_size_x_m / _y_m,
//           min_in_frame_fraction, min_visible_px, max_view_redraws (tabletop_family.h)
//   train_views: {kind, level, radius_m}      camera: {width, height}   noise: {model: none|kinect}
//   segmentation: {...} (methods/common/tabletop_segmentation.h)
//   evaluation: {correct_mssd_fraction, visual_mssd_fraction, vsd_tau_m, vsd_delta_m, vsd_threshold,
//                symmetries: geometric|appearance, stable_pose_tolerance_deg}
//   methods: [{name, label, params}]          registered PoseEstimators
//   paper.tables: [{id: table1, title, columns: [{key: <method label>, header, values: [per scene]}]}]
//                                             the paper's Table I, laid out next to ours (table1)
// Code: tabletop_family.h (internals), tabletop_params.cpp, tabletop_models.cpp, tabletop_scene.cpp,
// tabletop_scoring.cpp (recognition of one scene), tabletop_rows.cpp, tabletop_aggregate.cpp,
// tabletop_bop.cpp (dataset kind bop).
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP01TabletopRecognition(const ExperimentSpec& spec,
                                                                      const FamilyContext& context);

}  // namespace perceptbench::experiments
