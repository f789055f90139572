// Task family "p01_tabletop_recognition" (paper p01, Aldoma, Vincze, Rusu, Sec. IV-V, Table I):
// rendered table-top scenes seen by a Kinect-like camera (optional Kinect v1 noise model), the
// paper's segmentation (dominant plane removal + Euclidean clustering, methods/common/tabletop_segmentation.h),
// every cluster recognised independently by a registered PoseEstimator trained on rendered CAD
// views (42 icosahedron vertices by default), and the hidden 0-order affordances of every
// correctly recognised object retrieved from its stable poses (methods/p01_cvfh/affordances).
//
// Correct = right model and MSSD <= correct_mssd_fraction x diameter under the model's symmetries
// (BOP19 MSSD, experiments/evaluators/pose_metrics.h). Scenes: an explicit list of object counts
// (Table I), a randomized count (with Wilson 95% intervals), or an occlusion sweep over the visible
// fraction of a target object. Model sets: the procedural CAD library or YCB meshes.
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP01TabletopRecognition(const ExperimentSpec& spec,
                                                                      const FamilyContext& context);

}  // namespace perceptbench::experiments
