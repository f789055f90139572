// Geometry metrics: point-set distances (Chamfer, Hausdorff, RMS) for surface reconstruction, and
// absolute trajectory error for registration / SLAM. Points in metres, any common frame.
// Nearest neighbours are exact (NearestNeighborIndex, Eigen only).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::evaluators {

/// Distances between two point sets A and B via exact nearest neighbours, d(a, B) = min_b ||a - b||.
/// "a_to_b" fields are over a in A, "b_to_a" over b in B. Metres.
struct PointSetDistances {
  size_t count_a = 0;
  size_t count_b = 0;
  double mean_a_to_b = 0.0;  // mean_a d(a, B) ("accuracy" of a reconstruction A against ground truth B)
  double mean_b_to_a = 0.0;  // mean_b d(b, A) ("completeness")
  double rms_a_to_b = 0.0;   // sqrt(mean_a d(a, B)^2)
  double rms_b_to_a = 0.0;
  double max_a_to_b = 0.0;   // directed Hausdorff h(A, B)
  double max_b_to_a = 0.0;
  /// Chamfer distance, convention stated because papers differ: the MEAN of the two directed MEAN
  /// (unsquared) distances, (mean_a_to_b + mean_b_to_a) / 2. Others sum the two directions (x2) or use
  /// squared distances (e.g. the point-cloud deep-learning literature, Fan et al. CVPR 2017); convert
  /// from the fields above if a paper needs that.
  double chamfer = 0.0;
  /// Symmetric Hausdorff distance max(max_a_to_b, max_b_to_a) (Hausdorff 1914; as MeshLab / Cignoni et al.
  /// "Metro", 1998, on point samples).
  double hausdorff = 0.0;
};

/// Computes every field above. Either set empty: Status kInvalidInput (a distance to nothing is undefined);
/// a non-finite point: Status kInvalidInput naming its index.
Result<PointSetDistances> ComputePointSetDistances(const std::vector<Eigen::Vector3d>& a,
                                                   const std::vector<Eigen::Vector3d>& b);

/// Convenience wrappers over ComputePointSetDistances (same errors).
Result<double> ChamferDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);
Result<double> HausdorffDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

/// RMS over known correspondences: sqrt(mean_i ||a_i - b_i||^2), metres (e.g. registered keypoints).
/// Status on a size mismatch; NaN when both are empty.
Result<double> RmsCorrespondenceError(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

/// How the estimated trajectory is aligned to the ground truth before the error is taken.
enum class TrajectoryAlignment {
  kNone,        // positions compared as given (both already in one frame)
  kRigid,       // best rotation + translation (Horn 1987 closed form; Eigen::umeyama without scaling)
  kSimilarity,  // rotation + translation + scale (Umeyama 1991; monocular methods)
};

struct TrajectoryError {
  size_t count = 0;
  double rmse = 0.0;    // sqrt(mean_i ||S p_est_i - p_gt_i||^2), metres: the ATE of Sturm et al. IROS 2012
  double mean = 0.0;    // mean translational error, metres
  double median = 0.0;  // numpy-style median (linear interpolation), metres
  double max = 0.0;
  /// The alignment S applied to the estimate (p_gt ~ S p_est): identity for kNone; for kSimilarity its
  /// linear part is scale * rotation.
  Eigen::Matrix4d alignment = Eigen::Matrix4d::Identity();
  double scale = 1.0;
};

/// Absolute trajectory error (Sturm et al., "A Benchmark for the Evaluation of RGB-D SLAM Systems",
/// IROS 2012, TUM RGB-D `evaluate_ate.py`): align the estimated positions to the GT positions (same index
/// = same timestamp; association is the caller's job), then take the statistics of the residual norms.
/// Bad input (Status kInvalidInput): size mismatch, no positions, a non-finite position, or fewer than 3
/// positions (or all collinear) for kRigid / kSimilarity, where the alignment is not unique.
Result<TrajectoryError> AbsoluteTrajectoryError(const std::vector<Eigen::Vector3d>& estimated,
                                                const std::vector<Eigen::Vector3d>& ground_truth,
                                                TrajectoryAlignment alignment);

}  // namespace perceptbench::evaluators
