// 2D detection metrics: intersection over union, and average precision per class by two public
// definitions, so numbers can be checked against their reference code:
//  - PASCAL VOC (Everingham et al. 2010; devkit VOCevaldet.m, VOC2010 and later): detections of a class
//    in decreasing score order; each takes the ground-truth box of its image with the highest IoU; at
//    IoU >= the threshold (0.5) it is a true positive if that box is not yet taken, a false positive if
//    it is (a duplicate), and neither if the box is "difficult"; else a false positive. AP is the area
//    under the precision envelope over all recall points ("all-point interpolation").
//  - COCO (pycocotools COCOeval, iouType "bbox", area range "all", maxDets 100): per image, the
//    top-100 detections in decreasing score order each take the not-yet-taken ground-truth box of highest
//    IoU >= t (non-ignored boxes first); a detection on an ignored box is left out. AP at t is the mean
//    over the 101 recall thresholds 0, 0.01, ..., 1 of the precision envelope at the first point reaching
//    that recall (0 beyond the highest recall); COCO AP is the mean over t = 0.50, 0.55, ..., 0.95 and the
//    classes.
// Boxes are continuous pixel coordinates (x right, y down): a box spans [x_min, x_max) x [y_min, y_max),
// area (x_max - x_min)(y_max - y_min), as COCO's [x, y, w, h]. An inclusive integer box (the VOC devkit's
// convention, renderers/views/image_truth.h PixelBox) is {u_min, v_min, u_max + 1, v_max + 1}.
// Classes: every label of a ground-truth box or a detection. A class without a non-ignored ground-truth
// box has no AP (undefined, as VOC's NaN recall and COCO's -1) and is left out of the means.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::evaluators {

struct Box2d {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // pixels
};

/// Area of the intersection over the area of the union; 0 when the union is empty.
double IntersectionOverUnion(const Box2d& a, const Box2d& b);

/// The continuous box of the inclusive pixel box [u_min, u_max] x [v_min, v_max] (renderers/views/
/// image_truth.h PixelBox): {u_min, v_min, u_max + 1, v_max + 1}; an empty one has no area.
inline Box2d FromInclusivePixels(int u_min, int v_min, int u_max, int v_max) {
  return {double(u_min), double(v_min), double(std::max(u_max + 1, u_min)), double(std::max(v_max + 1, v_min))};
}

struct GroundTruthBox {
  int image = 0;  // any id of the image the box is in
  std::string label;
  Box2d box;
  bool ignore = false;  // VOC "difficult" / COCO "ignore": neither a miss nor a hit
};

struct DetectionBox {
  int image = 0;
  std::string label;
  Box2d box;
  double score = 0;  // higher = more confident
};

/// One class's precision-recall points (one per detection in decreasing score order, ignored ones
/// included with unchanged counts, as the devkit's arrays) and its AP.
struct ClassAveragePrecision {
  std::string label;
  size_t num_positive = 0;  // non-ignored ground-truth boxes
  size_t num_detections = 0;
  std::vector<double> precision, recall;
  double average_precision = 0;  // NaN when undefined
  bool undefined = false;        // num_positive == 0
};

struct DetectionSummary {
  std::vector<ClassAveragePrecision> per_class;  // sorted by label
  double mean_ap = 0;  // mean over defined classes; NaN when none is defined
};

/// PASCAL VOC AP per class at `iou_threshold` (VOC: 0.5) and their mean. Status for a box with
/// x_max < x_min or y_max < y_min, a non-finite coordinate or score, or a threshold outside (0, 1].
Result<DetectionSummary> VocAveragePrecision(const std::vector<GroundTruthBox>& truth,
                                             const std::vector<DetectionBox>& detections,
                                             double iou_threshold = 0.5);

/// What VOC's matching made of one detection.
enum class MatchOutcome { kTruePositive, kFalsePositive, kIgnored };
struct ScoredMatch {
  double score = 0;
  int image = 0;
  MatchOutcome outcome = MatchOutcome::kFalsePositive;
};
/// One class's detections in decreasing score order (ties in input order) after VOC's matching.
struct ClassMatches {
  std::string label;
  size_t num_positive = 0;  // non-ignored ground-truth boxes
  std::vector<ScoredMatch> matches;
};

/// The matching VocAveragePrecision scores, per class (sorted by label). Status as VocAveragePrecision.
Result<std::vector<ClassMatches>> VocMatches(const std::vector<GroundTruthBox>& truth,
                                             const std::vector<DetectionBox>& detections, double iou_threshold = 0.5);

struct CocoSummary {
  double ap = 0;    // mean over IoU 0.50:0.05:0.95, 101 recall points and the defined classes
  double ap50 = 0;  // the same at IoU 0.50 only
  double ap75 = 0;  // at IoU 0.75 only
  /// Per class, the mean over the 10 thresholds (NaN when undefined), sorted by label.
  std::vector<std::pair<std::string, double>> per_class;
};

/// COCO-style AP as above, keeping the max_detections highest-scoring detections per image and class
/// (pycocotools: 100). Status as VocAveragePrecision, or max_detections < 1. NaN means when no class is
/// defined.
Result<CocoSummary> CocoAveragePrecision(const std::vector<GroundTruthBox>& truth,
                                         const std::vector<DetectionBox>& detections, int max_detections = 100);

}  // namespace perceptbench::evaluators
