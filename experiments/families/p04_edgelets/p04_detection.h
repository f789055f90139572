// Task family "p04_edgelet_detection" (paper p04, edgelet constellations: detection of many textureless objects
// in cluttered images; its Fig. 7 "FPPI versus detection rate"). Generic over any registered ObjectDetector2d
// (methods/api/object_detector_2d.h): the methods learn hemisphere views of the objects (rendered once per run,
// cut to the object's box, depth 0 off the object as its mask) and detect in seeded 640x480 table-top images
// holding 1-4 of the objects at 0.5-1.2 m among distractors and occluders, with camera blur and noise. Each row
// (image, method) keeps the image's truth boxes and the method's detections, so the report scores every object
// over all images: VOC AP, FPPI vs detection rate (the curve over the detection scores, which is the sweep of an
// acceptance threshold such as p04's alpha when the score is monotone in the cost), time per frame, recall vs
// the visible fraction, and the edge-clutter share (Fig. 11's definition) of each image.
//
// Experiment keys (besides the common ones):
//   objects: [plier, wrench, ...]      CAD categories (the tools: CadEnvironment::kTools); unknown = error
//   distractors: [box, book, ...]      CAD categories of untrained clutter (variants 0-9)
//   training: {views: {kind: hemisphere, count, radius_m, min_elevation_deg}, paper_view_counts, crop_margin_px,
//              camera_effects (the test images' blur and noise on the views too)}
//   images: {count, width, height, targets: [min, max], distractors: [min, max], ignore_visible_below}
//   scene: {TabletopSceneParams fields}    camera_effects: {CameraEffectsParams fields}
//   evaluation: {iou_threshold, fppi_points: [..], canny_low, canny_high, pictures: {images, detections},
//                recall_stages (per-object recall diagnostics of p04_edgelets methods),
//                select_at_fppi (one of fppi_points: the table operating_point ranks the methods there)}
//   methods: [{name, label, params}]   any ObjectDetector2d; its own params are checked when planning
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP04EdgeletDetection(const ExperimentSpec& spec,
                                                                   const FamilyContext& context);

}  // namespace perceptbench::experiments
