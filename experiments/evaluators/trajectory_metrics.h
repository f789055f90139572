// Trajectory metrics of the TUM RGB-D benchmark (Sturm, Engelhard, Endres, Burgard, Cremers, "A
// Benchmark for the Evaluation of RGB-D SLAM Systems", IROS 2012, Sec. VI): the absolute trajectory
// error after aligning the estimate to the ground truth (Horn's closed form, here Umeyama 1991, which
// is Horn's with an optional scale: SE(3), or Sim(3) for monocular methods whose scale is free) and
// the relative pose error over a fixed interval, in frames or seconds.
//
// Poses are T_world_sensor (datasets/core/trajectory.h); estimate and ground truth may use
// different world frames (ATE aligns them; RPE does not need to). Metres, degrees, seconds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench::evaluators {

/// The statistics evaluate_ate.py / evaluate_rpe.py print: RMSE, mean, median (numpy), standard
/// deviation (numpy.std, population), min, max, over `count` errors.
struct ErrorStats {
  size_t count = 0;
  double rmse = 0.0, mean = 0.0, median = 0.0, std = 0.0, min = 0.0, max = 0.0;
};
/// NaN everywhere (count 0) for no errors.
ErrorStats SummarizeErrors(const std::vector<double>& errors);

/// Index pairs (ground truth, estimate) of poses whose timestamps differ by at most
/// `max_difference_s`, as the benchmark's associate.py matches them: candidate pairs by increasing
/// time difference, each pose used once; returned in ground-truth order.
std::vector<std::pair<size_t, size_t>> AssociateByTimestamp(const Trajectory& ground_truth, const Trajectory& estimate,
                                                            double max_difference_s = 0.02);

enum class TrajectoryAlignment { kSe3, kSim3 };

struct AteResult {
  ErrorStats translation_m;                // || t(gt_i) - S t(est_i) || over the associated poses
  std::vector<double> errors_m;            // per associated pose, in ground-truth order
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();  // estimate world -> ground-truth world (s R, t)
  double scale = 1.0;                      // s (1 for SE(3))
};

/// ATE (Sturm et al. eq. 2-3): S = argmin sum || t(gt_i) - S t(est_i) ||^2 by Eigen::umeyama over
/// the associated positions (with scaling for kSim3), then the RMSE of the translational residuals.
/// InvalidInput when fewer than 3 poses associate or the positions are degenerate (all on a line).
Result<AteResult> AbsoluteTrajectoryError(const Trajectory& ground_truth, const Trajectory& estimate,
                                          TrajectoryAlignment alignment = TrajectoryAlignment::kSe3,
                                          double max_difference_s = 0.02);

struct RpeResult {
  ErrorStats translation_m;   // || trans(E_i) ||
  ErrorStats rotation_deg;    // angle(E_i) = acos((trace(R(E_i)) - 1) / 2)
};

/// RPE (Sturm et al. eq. 1, 4): E_i = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j) with Q ground truth, P estimate (the
/// associated poses), j the pose `delta` after i: delta frames (delta_in_seconds false, integer
/// delta >= 1), or the associated pose whose time is closest to t_i + delta seconds (pairs whose
/// t_i + delta passes the last pose are left out; evaluate_rpe.py --delta_unit s). InvalidInput when
/// no pair remains or delta is not positive. Note: the benchmark's evaluate_rpe.py computes
/// (P_i^-1 P_j)(Q_i^-1 Q_j)^-1, a conjugate of the paper's E_i: the same rotation angle, but a
/// translation norm that differs when the relative rotations do (0.1002 m instead of 0.1 m for a 1 m
/// step with 10 % and 1 degree of drift); this follows the paper.
Result<RpeResult> RelativePoseError(const Trajectory& ground_truth, const Trajectory& estimate, double delta,
                                    bool delta_in_seconds, double max_difference_s = 0.02);

}  // namespace perceptbench::evaluators
