#include "experiments/evaluators/geometry_metrics.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "experiments/evaluators/nearest_neighbor.h"
#include "experiments/evaluators/timing_stats.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Relative size of the second principal extent below which a point set counts as collinear.
constexpr double kCollinearRelTolerance = 1e-9;

Status CheckFinite(const std::vector<Eigen::Vector3d>& pts, const char* name, const char* fn) {
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) {
      return InvalidInput(std::string(fn) + ": " + name + "[" + std::to_string(i) + "] is not finite");
    }
  }
  return Status::Ok();
}

struct Directed {
  double mean = 0.0, rms = 0.0, max = 0.0;
};

Directed DirectedDistances(const std::vector<Eigen::Vector3d>& from, const NearestNeighborIndex& to) {
  Directed d;
  double sum = 0.0, sum_sq = 0.0;
  for (const Eigen::Vector3d& p : from) {
    const double dist = to.NearestDistance(p);
    sum += dist;
    sum_sq += dist * dist;
    d.max = std::max(d.max, dist);
  }
  const double n = static_cast<double>(from.size());
  d.mean = sum / n;
  d.rms = std::sqrt(sum_sq / n);
  return d;
}

Eigen::Matrix3Xd ToMatrix(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Matrix3Xd m(3, pts.size());
  for (size_t i = 0; i < pts.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = pts[i];
  return m;
}

bool Collinear(const Eigen::Matrix3Xd& m) {
  const Eigen::Matrix3Xd centred = m.colwise() - m.rowwise().mean();
  const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
  return !(s[0] > 0.0) || s[1] <= kCollinearRelTolerance * s[0];
}

}  // namespace

Result<PointSetDistances> ComputePointSetDistances(const std::vector<Eigen::Vector3d>& a,
                                                   const std::vector<Eigen::Vector3d>& b) {
  if (a.empty() || b.empty()) {
    return InvalidInput("ComputePointSetDistances: point sets must be non-empty (|A| = " + std::to_string(a.size()) +
                        ", |B| = " + std::to_string(b.size()) + ")");
  }
  PB_RETURN_IF_ERROR(CheckFinite(a, "a", "ComputePointSetDistances"));
  PB_RETURN_IF_ERROR(CheckFinite(b, "b", "ComputePointSetDistances"));
  const NearestNeighborIndex index_a(a), index_b(b);
  const Directed ab = DirectedDistances(a, index_b);
  const Directed ba = DirectedDistances(b, index_a);
  PointSetDistances d;
  d.count_a = a.size();
  d.count_b = b.size();
  d.mean_a_to_b = ab.mean;
  d.mean_b_to_a = ba.mean;
  d.rms_a_to_b = ab.rms;
  d.rms_b_to_a = ba.rms;
  d.max_a_to_b = ab.max;
  d.max_b_to_a = ba.max;
  d.chamfer = 0.5 * (ab.mean + ba.mean);
  d.hausdorff = std::max(ab.max, ba.max);
  return d;
}

Result<double> ChamferDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  PB_ASSIGN_OR_RETURN(const PointSetDistances d, ComputePointSetDistances(a, b));
  return d.chamfer;
}

Result<double> HausdorffDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  PB_ASSIGN_OR_RETURN(const PointSetDistances d, ComputePointSetDistances(a, b));
  return d.hausdorff;
}

Result<double> RmsCorrespondenceError(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  if (a.size() != b.size()) {
    return InvalidInput("RmsCorrespondenceError: " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) +
                        " points");
  }
  if (a.empty()) return kNaN;
  double sum_sq = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum_sq += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum_sq / static_cast<double>(a.size()));
}

Result<TrajectoryError> AbsoluteTrajectoryError(const std::vector<Eigen::Vector3d>& estimated,
                                                const std::vector<Eigen::Vector3d>& ground_truth,
                                                TrajectoryAlignment alignment) {
  const char* fn = "AbsoluteTrajectoryError";
  if (estimated.size() != ground_truth.size()) {
    return InvalidInput(std::string(fn) + ": " + std::to_string(estimated.size()) + " estimated vs " +
                        std::to_string(ground_truth.size()) + " ground-truth positions");
  }
  if (estimated.empty()) return InvalidInput(std::string(fn) + ": no positions");
  PB_RETURN_IF_ERROR(CheckFinite(estimated, "estimated", fn));
  PB_RETURN_IF_ERROR(CheckFinite(ground_truth, "ground_truth", fn));

  TrajectoryError out;
  out.count = estimated.size();
  const Eigen::Matrix3Xd est = ToMatrix(estimated);
  const Eigen::Matrix3Xd gt = ToMatrix(ground_truth);
  if (alignment != TrajectoryAlignment::kNone) {
    if (estimated.size() < 3 || Collinear(est) || Collinear(gt)) {
      return InvalidInput(std::string(fn) +
                          ": alignment needs at least 3 non-collinear positions in both trajectories");
    }
    out.alignment = Eigen::umeyama(est, gt, alignment == TrajectoryAlignment::kSimilarity);
    out.scale = alignment == TrajectoryAlignment::kSimilarity
                    ? std::cbrt(out.alignment.topLeftCorner<3, 3>().determinant())
                    : 1.0;
  }
  const Eigen::Matrix3d L = out.alignment.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = out.alignment.topRightCorner<3, 1>();
  std::vector<double> residuals(estimated.size());
  double sum = 0.0, sum_sq = 0.0;
  for (size_t i = 0; i < estimated.size(); ++i) {
    residuals[i] = (L * estimated[i] + t - ground_truth[i]).norm();
    sum += residuals[i];
    sum_sq += residuals[i] * residuals[i];
    out.max = std::max(out.max, residuals[i]);
  }
  const double n = static_cast<double>(estimated.size());
  out.mean = sum / n;
  out.rmse = std::sqrt(sum_sq / n);
  out.median = Median(residuals);
  return out;
}

}  // namespace perceptbench::evaluators
