#include "experiments/evaluators/fppi_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace perceptbench::evaluators {

Result<std::vector<ClassFppiCurve>> FppiCurves(const std::vector<GroundTruthBox>& truth,
                                               const std::vector<DetectionBox>& detections, int num_images,
                                               double iou_threshold) {
  if (num_images < 1) return InvalidInput("FppiCurves: num_images must be >= 1 (got " + std::to_string(num_images) + ")");
  for (const auto& g : truth) {
    if (g.image < 0 || g.image >= num_images) {
      return InvalidInput("FppiCurves: ground-truth image id " + std::to_string(g.image) + " outside [0, num_images)");
    }
  }
  for (const auto& d : detections) {
    if (d.image < 0 || d.image >= num_images) {
      return InvalidInput("FppiCurves: detection image id " + std::to_string(d.image) + " outside [0, num_images)");
    }
  }
  PB_ASSIGN_OR_RETURN(const std::vector<ClassMatches> classes, VocMatches(truth, detections, iou_threshold));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ClassFppiCurve> curves;
  for (const ClassMatches& c : classes) {
    ClassFppiCurve curve;
    curve.label = c.label;
    curve.num_positive = c.num_positive;
    auto point = [&](double threshold, size_t tp, size_t fp) {
      FppiPoint p;
      p.score_threshold = threshold;
      p.true_positives = tp;
      p.false_positives = fp;
      p.detection_rate = c.num_positive > 0 ? double(tp) / double(c.num_positive) : nan;
      p.fppi = double(fp) / num_images;
      return p;
    };
    curve.points.push_back(point(std::numeric_limits<double>::infinity(), 0, 0));
    size_t tp = 0, fp = 0;
    for (size_t i = 0; i < c.matches.size(); ++i) {
      tp += c.matches[i].outcome == MatchOutcome::kTruePositive ? 1 : 0;
      fp += c.matches[i].outcome == MatchOutcome::kFalsePositive ? 1 : 0;
      // One point after the last detection of each distinct score.
      if (i + 1 == c.matches.size() || c.matches[i + 1].score != c.matches[i].score) {
        curve.points.push_back(point(c.matches[i].score, tp, fp));
      }
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

double DetectionRateAtFppi(const ClassFppiCurve& curve, double max_fppi) {
  if (curve.num_positive == 0) return std::numeric_limits<double>::quiet_NaN();
  double best = 0.0;
  for (const FppiPoint& p : curve.points) {
    if (p.fppi <= max_fppi) best = std::max(best, p.detection_rate);
  }
  return best;
}

Result<double> ClutterShare(const Image<uint8_t>& edges, const Image<uint8_t>& target, int boundary_px) {
  if (edges.channels != 1 || target.channels != 1) return InvalidInput("ClutterShare: images must be single-channel");
  if (edges.width != target.width || edges.height != target.height) {
    return InvalidInput("ClutterShare: edge image and target mask differ in size");
  }
  if (boundary_px < 0) return InvalidInput("ClutterShare: boundary_px must be >= 0");
  const int w = edges.width, h = edges.height;
  size_t all = 0, clutter = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (edges.at(u, v) == 0) continue;
      ++all;
      bool on_target = false;
      for (int dv = -boundary_px; dv <= boundary_px && !on_target; ++dv) {
        for (int du = -boundary_px; du <= boundary_px && !on_target; ++du) {
          const int x = u + du, y = v + dv;
          on_target = x >= 0 && x < w && y >= 0 && y < h && target.at(x, y) != 0;
        }
      }
      clutter += on_target ? 0 : 1;
    }
  }
  if (all == 0) return std::numeric_limits<double>::quiet_NaN();
  return double(clutter) / double(all);
}

}  // namespace perceptbench::evaluators
