// Mode A's ROI geometry (p07_retrieval, roi_extrinsic_error): inclusive pixel boxes, their IoU, and the
// seeded pose error between the depth camera that finds the clusters and the colour camera whose image
// is queried (camera frame, metres and degrees).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "datasets/core/rng.h"

namespace perceptbench::experiments::p07 {

/// An inclusive pixel box [u0, u1] x [v0, v1]; empty while u1 < u0 or v1 < v0.
struct PixelBox {
  int u0 = std::numeric_limits<int>::max(), v0 = std::numeric_limits<int>::max(), u1 = -1, v1 = -1;
  void Add(int u, int v) { u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v); }
  bool Empty() const { return u1 < u0 || v1 < v0; }
  /// Pixels inside (0 when empty).
  double Area() const { return Empty() ? 0.0 : double(u1 - u0 + 1) * double(v1 - v0 + 1); }
};

/// Intersection over union of two boxes' pixels; 0 when both are empty.
double BoxIou(const PixelBox& a, const PixelBox& b);

/// The colour camera's pose error relative to the depth camera's: a rotation by `rotation_deg` about a
/// uniformly drawn axis, then a translation of `translation_m` along a uniformly drawn direction
/// (p_colour = T * p_depth). Draws from `rng` only.
Eigen::Isometry3d DrawExtrinsicError(double rotation_deg, double translation_m, Rng& rng);

}  // namespace perceptbench::experiments::p07
