// p05 (Olufs and Vincze) Sec. III-A: the Manhattan frame from per-pixel normals by random sampling.
//
// A hypothesis comes from three random valid pixels A, B1, B2 (positions A, B1, B2, normal a at A):
//   N1 = a,  N2 = (B2 - B1) - a (a . (B2 - B1))  (positions, not normals),  N3 = N1 x N2,
// N2 and N3 normalised (the paper's Fig. 5: A on the floor, B1 and B2 on one wall). The error of a
// normal n is e(n) = min_k acos|n . N_k| (axes have no sign). Three scorers over the same draws:
//   RANSAC   maximise the inlier count, inlier: e <= T;
//   MSAC     minimise sum min(e, T) (Torr and Zisserman 2000);
//   variant  minimise sum (e if e <= T, else multiplier * T) (the paper's "10 times as max constant
//            error": a large constant outlier cost that prefers the largest frame in the view).
// e and T in degrees. All three need only the inlier count and the sum of e over the inliers.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "methods/api/manhattan_estimator.h"

namespace perceptbench::p05 {

enum class Scorer { kRansac, kMsac, kVariant };
inline std::array<std::pair<Scorer, const char*>, 3> EnumNames(Scorer) {
  return {{{Scorer::kRansac, "ransac"}, {Scorer::kMsac, "msac"}, {Scorer::kVariant, "variant"}}};
}

/// Thresholds of the scorers (paper Sec. III-A).
struct ScoringParams {
  double threshold_deg = 5.0;        // T: "5 degrees as threshold"; in (0, 30]
  double outlier_multiplier = 10.0;  // the variant's outlier cost, in units of T ("10 times"); >= 1
};

/// The hypothesis of pixels A, B1, B2 (a: A's unit normal; A's position plays no part; B1, B2:
/// positions, metres) as the columns N1, N2, N3 (orthonormal, right-handed), or nullopt when
/// |N2| < min_n2_norm_m (B2 - B1 almost parallel to a, or B1 = B2).
std::optional<Eigen::Matrix3d> HypothesisFromPixels(const Eigen::Vector3d& a, const Eigen::Vector3d& B1,
                                                    const Eigen::Vector3d& B2, double min_n2_norm_m);

/// e(n) = min_k acos|n . axes.col(k)| in radians (n unit; axes orthonormal columns), in [0, ~0.955].
double AxisErrorRad(const Eigen::Vector3d& n, const Eigen::Matrix3d& axes);

/// The valid pixels of a grid in the layout the scorer streams (structure of arrays, float).
struct ScoringSet {
  std::vector<float> nx, ny, nz;         // unit normals, camera frame
  std::vector<Eigen::Vector3f> points;   // camera frame, metres
  std::vector<uint32_t> pixel;           // index into the grid (v * width + u)
  size_t size() const { return pixel.size(); }
};
/// Every pixel with a finite point and a finite, non-zero normal (normals renormalised).
ScoringSet CollectValidPixels(const OrientedGrid& grid);

/// What one hypothesis scores over a set: all three scorers' costs derive from these two numbers.
struct HypothesisScore {
  int64_t inliers = 0;            // pixels with e <= T
  double inlier_error_deg = 0.0;  // sum of e over the inliers, degrees
  /// The cost to minimise: RANSAC -inliers; MSAC inlier_error + outliers T; the variant
  /// inlier_error + outliers multiplier T (degrees). `pixels` = the set's size.
  double Cost(Scorer scorer, size_t pixels, const ScoringParams& params) const;
};

/// Scores `axes` (orthonormal columns) over every pixel of `set`. e is evaluated as
/// 2 asin(sqrt((1 - c) / 2)) with c = max_k |n . N_k| and a 4-term series of asin, exact to < 1e-6 rad
/// for e <= 30 degrees; float arithmetic per pixel (the normals are float), sums in double.
HypothesisScore ScoreHypothesis(const ScoringSet& set, const Eigen::Matrix3d& axes, const ScoringParams& params);

/// The best hypothesis of one scorer after a budget of draws.
struct BudgetBest {
  int budget = 0;            // draws made (rejected draws count: the paper's iterations)
  bool found = false;        // false when every draw so far was rejected
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // N1 N2 N3 of the best hypothesis
  HypothesisScore score;
  double cost = 0.0;         // HypothesisScore::Cost of the scorer
};

/// One sample sequence, scored by several scorers: draw i picks A, B1, B2 uniformly (with
/// replacement) among the set's pixels from Rng(seed); `budgets` must be ascending and positive.
/// result[s][b] is scorer s's best over the first budgets[b] draws (ties keep the earlier draw), so
/// the scorers differ only in how they score. REQUIRES: set non-empty (checked).
std::vector<std::vector<BudgetBest>> BestAtBudgets(const ScoringSet& set, const std::vector<int>& budgets,
                                                   const std::vector<Scorer>& scorers, const ScoringParams& params,
                                                   double min_n2_norm_m, uint64_t seed);

/// The rotation R_cam_world (columns X, Y, Z) of hypothesis `axes` fixed among its 24 symmetric
/// forms: Z = the axis nearest prior.up_camera (signed towards it); X = the signed remaining axis
/// nearest the previous X (prior.previous_R_cam_world), or the camera's +x without one; Y = Z x X.
Eigen::Matrix3d StableAxes(const Eigen::Matrix3d& axes, const ManhattanPrior& prior);

/// Per pixel of `grid`: the axis k of R_cam_world within `threshold_deg` of its normal
/// (|n . R.col(k)| >= cos threshold), else kNone; kNone at invalid pixels.
std::vector<ManhattanLabel> LabelPixels(const OrientedGrid& grid, const Eigen::Matrix3d& R_cam_world,
                                        double threshold_deg);

}  // namespace perceptbench::p05
