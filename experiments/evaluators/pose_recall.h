// From per-target pose errors to BOP scores: thresholds, normalisation, greedy matching, recall and
// Average Recall (BOP Challenge 2019 rules, thodan/bop_toolkit scripts/eval_bop19_pose.py,
// scripts/eval_calc_scores.py, bop_toolkit_lib/pose_matching.py and score.py).
//
// Correctness is strict: an estimate is correct when error < threshold (pose_matching.match_poses).
// An error that is NaN or +inf (no estimate, failed method) is never correct.
#pragma once

#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::evaluators {

/// numpy.arange(start, stop, step) as float64: start + i * step for i = 0 .. ceil((stop - start) / step) - 1.
/// Reproduces BOP's threshold values bit for bit (e.g. the third MSSD threshold is 0.15000000000000002),
/// which matters at the boundary of the strict "<" test.
std::vector<double> NumpyArange(double start, double stop, double step);

/// BOP19 MSSD thresholds: np.arange(0.05, 0.51, 0.05), fractions of the object diameter (10 values).
std::vector<double> BopMssdThresholds();
/// BOP19 MSPD thresholds: np.arange(5, 51, 5), pixels at a 640-pixel-wide image (10 values).
std::vector<double> BopMspdThresholds();
/// BOP19 VSD misalignment tolerances tau and correctness thresholds theta: both np.arange(0.05, 0.51, 0.05)
/// (tau as a fraction of the diameter, vsd_normalized_by_diameter = True).
std::vector<double> BopVsdTaus();
std::vector<double> BopVsdThresholds();

/// MSSD (and ADD/ADI) normalisation of eval_calc_scores.py: error / diameter. NaN if diameter <= 0.
double NormalizeByDiameter(double error_m, double diameter_m);
/// MSPD normalisation of eval_calc_scores.py: error_px * 640 / image_width_px. NaN if width <= 0.
double NormalizeByImageWidth(double error_px, int image_width_px);

/// Fraction of targets whose error is strictly below `threshold`. `errors` has one entry per target (GT
/// instance), +inf or NaN where no estimate matched. NaN when `errors` is empty.
double RecallAtThreshold(const std::vector<double>& errors, double threshold);

/// BOP Average Recall over a threshold list: mean_th RecallAtThreshold(errors, th), e.g. AR_MSSD with
/// BopMssdThresholds() on diameter-normalised MSSD, AR_MSPD with BopMspdThresholds() on width-normalised
/// MSPD. NaN when `errors` or `thresholds` is empty.
double AverageRecall(const std::vector<double>& errors, const std::vector<double>& thresholds);

/// AR_VSD: mean recall over all (tau, theta) pairs. vsd_errors[target][i_tau] is the VSD error of that
/// target at taus[i_tau] (the output of Vsd() per target; +inf/NaN rows for unmatched targets are
/// allowed). Status when a row's length differs from the others; NaN when there are no targets, taus or
/// thresholds.
Result<double> AverageRecallVsd(const std::vector<std::vector<double>>& vsd_errors,
                                const std::vector<double>& thresholds);

/// One pose estimate of an object in an image: its confidence and its error w.r.t. each GT instance of
/// the same object in that image (errors_to_gt[g]; +inf/NaN where not computed).
struct ScoredEstimate {
  double score = 0.0;
  std::vector<double> errors_to_gt;
};

/// Greedy matching of bop_toolkit_lib/pose_matching.py match_poses, one image and one object:
/// estimates are visited in decreasing score (stable for equal scores, as Python's sorted), only the first
/// `max_estimates` if > 0; each takes the still unmatched valid GT with the smallest error strictly below
/// `threshold` (ties: the lowest GT index). Returns, per GT, the index of its matched estimate or -1.
/// `gt_valid` empty means all GTs valid. Status when a row of errors_to_gt or gt_valid has the wrong size.
struct PoseMatches {
  std::vector<int> estimate_of_gt;  // per GT: index into the estimates vector, or -1
  std::vector<double> error_of_gt;  // per GT: the matched error, or +inf
};
Result<PoseMatches> MatchPosesGreedy(const std::vector<ScoredEstimate>& estimates, size_t num_gt,
                                     const std::vector<bool>& gt_valid, double threshold, int max_estimates = 0);

}  // namespace perceptbench::evaluators
