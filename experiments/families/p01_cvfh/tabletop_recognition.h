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

Result<std::unique_ptr<PlannedExperiment>> PlanP01TabletopRecognition(const ExperimentSpec& spec);

namespace p01 {

/// Wilson score interval of a recognition rate, a binomial proportion (E. B. Wilson, "Probable
/// inference, the law of succession, and statistical inference", JASA 22, 1927) at z (1.96 = 95%),
/// clamped to [0, 1]. successes <= n; n = 0 gives [0, 1].
struct WilsonInterval {
  double low = 0.0, high = 1.0;
};
WilsonInterval Wilson(int successes, int n, double z = 1.959963984540054);

}  // namespace p01

}  // namespace perceptbench::experiments
