// What the sliding-template detectors of this folder share (opencv_template_matching, opencv_linemod): the
// template scales of a scale range, and greedy per-label non-maximum suppression of their boxes.
#pragma once

#include <vector>

#include "methods/api/object_detector_2d.h"

namespace perceptbench {

/// `steps` scales in geometric progression from `min` to `max` (one step: `min` only).
std::vector<double> GeometricScales(double min, double max, int steps);

/// Intersection over union of two boxes (0 when they do not overlap).
double BoxIou(const ImageBox& a, const ImageBox& b);

/// Greedy per-label NMS: the detections in the order of object_detector_2d.h (score down, then label, x_min,
/// y_min, template id), each kept unless it overlaps a kept one of its label by IoU > nms_iou.
std::vector<Detection2d> SuppressPerLabel(std::vector<Detection2d> all, double nms_iou);

}  // namespace perceptbench
