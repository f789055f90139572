// What the particle-filter localizers share (methods/baselines/mcl, methods/p10_rgbd_mcl): drawing
// planar poses from a Gaussian belief and the particles' weighted estimate.
//
// Poses are (x m, y m, theta rad) on the floor, theta wrapped to (-pi, pi].
#pragma once

#include <Eigen/Core>
#include <vector>

#include "datasets/core/rng.h"
#include "datasets/core/status.h"
#include "methods/api/localizer.h"

namespace perceptbench {

/// Appends `n` draws from N(belief.mean, belief.covariance) (through the covariance's eigen
/// decomposition, so a singular PSD covariance works). Errors: a non-finite mean or covariance, a
/// covariance that is not symmetric or not positive semi-definite (nothing appended then).
Status DrawFromGaussianBelief(const PoseBelief& belief, int n, Rng& rng, std::vector<Eigen::Vector3d>* out);

/// The weighted mean (circular in theta) and covariance (theta differences wrapped) of the poses.
/// REQUIRES: weights normalised, one per pose.
void WeightedPlanarEstimate(const std::vector<Eigen::Vector3d>& poses, const std::vector<double>& weights,
                            Eigen::Vector3d* mean, Eigen::Matrix3d* covariance);

}  // namespace perceptbench
