// Task family "p05_normals" (paper p05, Olufs and Vincze 2011, issue 21), Fig. 3: the normals the
// Manhattan frame is estimated from, compared on Kinect v1 sequences rendered along tours through
// procedural buildings (every frame_step-th pose), against the renderer's exact normals.
//
// Per trial one sequence; per processed frame and normal method (methods/p05_manhattan/normals.h's
// integral images with their params, normal_baselines.h's kd-tree and FALS normals): the time, and
// per pixel class of experiments/evaluators/normal_metrics.h (planar / edge / border, from the true
// normals) the mean angle to the truth and the share within within_deg; labels X / Y / Z / None at
// label_deg from the estimated and from the true normals against the true room frame, scored as
// precision (labelled pixels whose label is the truth's) and recall (truly labelled pixels given
// their label). One row per (trial, method) with the sums over its frames.
//
// Experiment keys (besides the common ones):
//   sequences: [...]                 as p05_manhattan (sequence_odometry's SequenceSpec)
//   frame_step, camera, noise        as p05_manhattan (p05_sequences.h)
//   normal_methods: [{name, kind: integral | kdtree | fals, params}]
//       integral: params = NormalParams (normals.h); kdtree: params {radius_m}; fals: params {window_px}
//   classes: {planar_radius_px, planar_angle_deg, border_px}  (NormalClassParams)
//   within_deg: D                    the "share within D degrees" column
//   label_deg: D                     the labels' threshold
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP05Normals(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
