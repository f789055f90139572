// Mode A's ROI geometry (p07_retrieval, roi_extrinsic_error): the seeded pose error between the depth
// camera that finds the clusters and the colour camera whose image is queried (camera frame, metres and
// degrees).
#pragma once

#include <Eigen/Geometry>

#include "datasets/core/rng.h"

namespace perceptbench::experiments::p07 {

/// The colour camera's pose error relative to the depth camera's: a rotation by `rotation_deg` about a
/// uniformly drawn axis, then a translation of `translation_m` along a uniformly drawn direction
/// (p_colour = T * p_depth). Draws from `rng` only.
Eigen::Isometry3d DrawExtrinsicError(double rotation_deg, double translation_m, Rng& rng);

}  // namespace perceptbench::experiments::p07
