// Task family "p04_edgelet_timing" (paper p04, edgelet constellations, Sec. IV-B and IV-C): the edgelet detector
// (p04_edgelets, trained on hemisphere views as in p04_edgelet_detection) searched with per-call budgets.
//   mode first_detection (Fig. 10, scalability): one uncluttered image per target (the target alone on the
//     table), libraries of 1..10 objects that always hold the target (p04_timing.h, LibraryObjects), `seeds`
//     seeded searches per (target, library) without a budget, each stopped at its first correct detection:
//     time and pairs tried until then, and the library's size (entries, MB).
//   mode budget (Figs. 6 and 8): the frames of a clip (a table-top scene with `clip.objects` of the objects and
//     distractors, the camera circling the table, ClipCameraPoses) searched from scratch under 1000 / f ms per
//     frame (the line detector included) for each frame rate f, `seeds` times, with each library: recall and
//     precision against f, the pairs tried, the frame rate at 50 % recall; Fig. 6 is one frame at 5 fps, 5 seeds.
//     With clip.per_object (Figs. 9, 11) one clip per listed object (the object among the distractors): the gaps
//     between frames with a correct detection (Fig. 9) and, with clip.add_distractors (distractors appearing one by
//     one), success and time against the frame's edge-clutter share (Fig. 11).
// Timing is machine-bound: run these files with --threads 1 on an idle machine for figures to publish.
//
// Experiment keys (besides the common ones):
//   objects: [parts_box, plier, ...]   the library's objects in the order they are added (CAD tools)
//   distractors: [box, book, ...]      untrained clutter of the clip (mode budget)
//   training: {views: {...}, paper_view_counts, crop_margin_px}   as p04_edgelet_detection
//   images: {width, height}            scene: {TabletopSceneParams}   camera_effects: {CameraEffectsParams}
//   mode: first_detection | budget
//   first_detection: {targets: [..], library_sizes: [..], seeds}
//   budget: {frame_rates: [..], library_sizes: [..], seeds, frames, recall_claims: [{library_size, frame_rate}],
//            clip: {objects, distractors, sweep_deg, per_object: [..], add_distractors}}
//   evaluation: {iou_threshold, recall_level, ignore_visible_below, gap_within_frames, canny_low, canny_high,
//                clutter_claim_low, clutter_claim_high}
//   methods: [{name: p04_edgelets, params: {...}}]   the one detector (its budgets are replaced per search)
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP04EdgeletTiming(const ExperimentSpec& spec,
                                                                const FamilyContext& context);

}  // namespace perceptbench::experiments
