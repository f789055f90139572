#include "methods/baselines/opencv_images/box_suppression.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace perceptbench {

std::vector<double> GeometricScales(double min, double max, int steps) {
  if (steps <= 1) return {min};
  std::vector<double> scales;
  for (int i = 0; i < steps; ++i) scales.push_back(min * std::pow(max / min, double(i) / (steps - 1)));
  return scales;
}

double BoxIou(const ImageBox& a, const ImageBox& b) {
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  if (w <= 0 || h <= 0) return 0.0;
  const double inter = w * h;
  return inter / (a.width() * a.height() + b.width() * b.height() - inter);
}

std::vector<Detection2d> SuppressPerLabel(std::vector<Detection2d> all, double nms_iou) {
  std::sort(all.begin(), all.end(), [](const Detection2d& a, const Detection2d& b) {
    return std::make_tuple(-a.score, a.label, a.box.x_min, a.box.y_min, a.template_id) <
           std::make_tuple(-b.score, b.label, b.box.x_min, b.box.y_min, b.template_id);
  });
  std::vector<Detection2d> kept;
  for (Detection2d& d : all) {
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const Detection2d& k) {
      return k.label == d.label && BoxIou(k.box, d.box) > nms_iou;
    });
    if (!overlaps) kept.push_back(std::move(d));
  }
  return kept;
}

}  // namespace perceptbench
