// Localization metrics (issue 14, "Evaluators"): the error of a localizer's pose per frame against
// ground truth in the map frame (no alignment: a localizer estimates poses in the map it is given,
// unlike odometry, whose ATE aligns first), success (error below a threshold within a time) and the
// time to converge, as global-localization evaluations of Monte Carlo localization report them
// (Thrun, Burgard and Fox, Probabilistic Robotics, Sec. 8.3.5: error over time from a uniform start).
#pragma once

#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench::evaluators {

struct LocalizationError {
  double time_s = 0.0;         // the estimate's timestamp
  double translation_m = 0.0;  // || t(gt) - t(est) ||
  double rotation_deg = 0.0;   // angle of R(gt)^T R(est), in [0, 180]
};

/// The error of every estimate pose with a ground-truth pose within `max_difference_s`
/// (AssociateByTimestamp, trajectory_metrics.h), in the estimate's time order. InvalidInput for a
/// negative max_difference_s.
Result<std::vector<LocalizationError>> LocalizationErrorOverTime(const Trajectory& ground_truth,
                                                                 const Trajectory& estimate,
                                                                 double max_difference_s = 0.02);

struct ConvergenceCriteria {
  double max_translation_m = 0.5;   // converged: translation error at most this
  double max_rotation_deg = 180.0;  // and rotation error at most this (180 = translation only)
  double within_s = 30.0;           // success: converged no later than this after the first error's time
};

struct LocalizationOutcome {
  /// First time (from the first error's time) the error meets the criteria; NaN if never.
  double first_below_s = 0.0;
  /// Time to converge: the first time from which every later error meets the criteria (the error
  /// stays below to the end); NaN if the last error does not meet them.
  double converged_s = 0.0;
  bool success = false;  // converged_s <= within_s
  /// Mean translation and rotation error from convergence to the end (NaN when not converged).
  double mean_translation_after_m = 0.0;
  double mean_rotation_after_deg = 0.0;
  size_t frames = 0;
};

/// Success and time to converge from errors in time order. InvalidInput for no errors, times out of
/// order, or a negative threshold.
Result<LocalizationOutcome> EvaluateConvergence(const std::vector<LocalizationError>& errors,
                                                const ConvergenceCriteria& criteria = {});

}  // namespace perceptbench::evaluators
