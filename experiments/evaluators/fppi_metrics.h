// Detection rate against false positives per image (FPPI), per class, the curve of paper p04's Fig. 7
// ("FPPI versus Detection rate", PASCAL overlap criterion), and the edge-clutter share of its Fig. 11.
//
// FPPI curve: the detections of a class are taken in decreasing score order (ties keep the input order) and
// matched exactly as detection_metrics.h's VocAveragePrecision does: each takes the ground-truth box of its image
// with the highest IoU; at IoU >= the threshold it is a true positive when that box is not yet taken, a false
// positive when it is (a duplicate), neither when the box is ignored; else a false positive. Lowering a score
// threshold through the detections' scores gives one point per distinct score: detection rate = true
// positives / non-ignored ground-truth boxes, FPPI = false positives / images. A detector's acceptance
// threshold (paper p04's alpha on its cost E) swept over its range gives the same curve when the detection
// score is a monotone function of that cost.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "experiments/evaluators/detection_metrics.h"

namespace perceptbench::evaluators {

struct FppiPoint {
  double score_threshold = 0;  // detections with score >= this are kept
  size_t true_positives = 0;
  size_t false_positives = 0;
  double detection_rate = 0;  // true_positives / num_positive; NaN when num_positive == 0
  double fppi = 0;            // false_positives / num_images
};

struct ClassFppiCurve {
  std::string label;
  size_t num_positive = 0;        // non-ignored ground-truth boxes of the class
  std::vector<FppiPoint> points;  // by decreasing threshold; the first is (+inf, 0 TP, 0 FP)
};

/// One curve per class (every label of a ground-truth box or a detection), sorted by label. `num_images` >= 1
/// counts the images scored, those without boxes or detections included. Status as VocAveragePrecision, or
/// num_images < 1, or an image id outside [0, num_images).
Result<std::vector<ClassFppiCurve>> FppiCurves(const std::vector<GroundTruthBox>& truth,
                                               const std::vector<DetectionBox>& detections, int num_images,
                                               double iou_threshold = 0.5);

/// The highest detection rate of a point with fppi <= max_fppi (0 when none; NaN when num_positive == 0).
double DetectionRateAtFppi(const ClassFppiCurve& curve, double max_fppi);

/// The share of edge pixels that do not belong to the target, paper p04 Fig. 11's clutter percentage
/// ("non-target / all edge pixels", from masks): an edge pixel (edges != 0) belongs to the target when a pixel
/// of the target mask (target != 0) lies within `boundary_px` of it (Chebyshev distance), so the silhouette
/// edge that falls just outside the mask still counts as the target's. Both images single-channel and of one
/// size (InvalidInput otherwise); NaN when there is no edge pixel.
Result<double> ClutterShare(const Image<uint8_t>& edges, const Image<uint8_t>& target, int boundary_px = 1);

}  // namespace perceptbench::evaluators
