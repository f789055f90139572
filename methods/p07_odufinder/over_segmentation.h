// ODUfinder's keypoint over-segmentation (paper p07, Sec. IV-B and V-C): region growing on the image
// positions of the SIFT keypoints with a radius that adapts to their number, so one object gives
// several texture "islands" that are queried one by one.
//
// Adaptive radius, Eq. (1) as the text defines it (A is the x where the function is the mean of its
// extremes, K its slope; the printed Eq. (1) puts K outside the logistic, a typesetting error, see
// papers/notes/p07_odufinder.md Sec. 2.2; the reference code has K inside):
//   r^2(x) = (r2_max - r2_min) (1 - logsig(K (x - A))) + r2_min,   logsig(t) = 1 / (1 + e^-t),
// x = keypoints in the image, A = 800, K = 0.02, r2_min = 200, r2_max = 600 px^2 (the paper's
// "rmin = 200, rmax = 600" are squared radii: the reference code hands them to ANN's squared-radius
// search, r = 14.1 .. 24.5 px). `units: linear` reads them as radii in pixels (r = 200 .. 600 px,
// the misreading the notes warn about, an ablation); fixed_radius_px > 0 replaces the law (ablation).
//
// Region growing (Sec. V-C): start from a keypoint in no cluster, add every keypoint within r of it,
// repeat for each added keypoint, until every keypoint is assigned; seeds in keypoint index order.
// `core_rule: components` is that text (the connected components of the graph of pairs closer than
// r); `core_rule: reference` is the reference code's rule: a keypoint's neighbours join only when more
// than core_min_unassigned (3) of them are still unassigned (a DBSCAN-like core point), which stops
// chaining through sparse keypoints; a keypoint popped (depth first) after its neighbours were taken
// by others does not grow, so border keypoints of a patch can stay clusters of one. Neighbours are
// visited nearest first (ANN's order). Distances are Euclidean in pixels; "within r" is d^2 <= r^2.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::p07 {

enum class RadiusUnits { kSquared, kLinear };
inline std::array<std::pair<RadiusUnits, const char*>, 2> EnumNames(RadiusUnits) {
  return {{{RadiusUnits::kSquared, "squared"}, {RadiusUnits::kLinear, "linear"}}};
}

enum class CoreRule { kComponents, kReference };
inline std::array<std::pair<CoreRule, const char*>, 2> EnumNames(CoreRule) {
  return {{{CoreRule::kComponents, "components"}, {CoreRule::kReference, "reference"}}};
}

struct OverSegmentationParams {
  double a_keypoints = 800.0;  // A, Eq. (1): the keypoint count at the mid radius (paper Sec. IV-B)
  double k_slope = 0.02;       // K, Eq. (1): slope of the logistic, 1 / keypoints (paper Sec. IV-B)
  double r2_min = 200.0;       // px^2 (squared units) or px (linear): the radius law's minimum (paper)
  double r2_max = 600.0;       // ... and its maximum (paper; the reference code: 600.9)
  RadiusUnits units = RadiusUnits::kSquared;
  double fixed_radius_px = 0.0;  // > 0: every image uses this radius, pixels (ablation; 0 = Eq. 1)
  CoreRule core_rule = CoreRule::kReference;
  // Reference rule: neighbours join only when more than this many are unassigned (reference code: 3;
  // not in the paper).
  int core_min_unassigned = 3;

  /// Names the bad field (r2_min > r2_max, a negative radius, K <= 0, ...).
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("a_keypoints", a_keypoints);
    f("k_slope", k_slope);
    f("r2_min", r2_min);
    f("r2_max", r2_max);
    f("units", units);
    f("fixed_radius_px", fixed_radius_px);
    f("core_rule", core_rule);
    f("core_min_unassigned", core_min_unassigned);
  }
};

/// The corrected Eq. (1): r^2 in px^2 for x keypoints (squared units), i.e. the value of the law.
double Eq1Value(double keypoints, const OverSegmentationParams& p);

/// The growing radius in pixels for an image of `keypoints` keypoints: fixed_radius_px when > 0, else
/// sqrt(Eq1Value) (squared units) or Eq1Value itself (linear units).
double GrowingRadiusPx(double keypoints, const OverSegmentationParams& p);

/// An image position, pixels.
struct PointUv {
  float u = 0.f, v = 0.f;
};

/// Cluster index of every point (0-based, numbered in the order their seeds are met), grown at
/// `radius_px` under `rule` (see the file comment). Every point gets a cluster (a point with no
/// neighbour is a cluster of one). A grid of radius-sized cells finds the neighbours.
std::vector<int> GrowRegions(const std::vector<PointUv>& points, double radius_px, CoreRule rule,
                             int core_min_unassigned);

}  // namespace perceptbench::p07
