#include "experiments/evaluators/trajectory_metrics.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/evaluators/timing_stats.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kPi = 3.14159265358979323846;

double RotationAngleDeg(const Eigen::Matrix3d& R) {
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / kPi;
}

}  // namespace

ErrorStats SummarizeErrors(const std::vector<double>& e) {
  ErrorStats s;
  s.count = e.size();
  if (e.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.rmse = s.mean = s.median = s.std = s.min = s.max = nan;
    return s;
  }
  double sq = 0.0;
  for (double v : e) sq += v * v;
  s.rmse = std::sqrt(sq / e.size());
  s.mean = Mean(e);
  s.median = Median(e);
  double var = 0.0;
  for (double v : e) var += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(var / e.size());
  s.min = Min(e);
  s.max = Max(e);
  return s;
}

std::vector<std::pair<size_t, size_t>> AssociateByTimestamp(const Trajectory& a, const Trajectory& b, double max_dt) {
  struct Candidate {
    double dt;
    size_t i, j;
  };
  std::vector<Candidate> candidates;
  size_t first = 0;  // both are sorted by time: a window of b per pose of a
  for (size_t i = 0; i < a.size(); ++i) {
    while (first < b.size() && b[first].timestamp_s < a[i].timestamp_s - max_dt) ++first;
    for (size_t j = first; j < b.size() && b[j].timestamp_s <= a[i].timestamp_s + max_dt; ++j) {
      candidates.push_back({std::abs(a[i].timestamp_s - b[j].timestamp_s), i, j});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.dt < y.dt; });
  std::vector<bool> used_a(a.size(), false), used_b(b.size(), false);
  std::vector<std::pair<size_t, size_t>> out;
  for (const Candidate& c : candidates) {
    if (used_a[c.i] || used_b[c.j]) continue;
    used_a[c.i] = used_b[c.j] = true;
    out.emplace_back(c.i, c.j);
  }
  std::sort(out.begin(), out.end());
  return out;
}

Result<AteResult> AbsoluteTrajectoryError(const Trajectory& gt, const Trajectory& est, TrajectoryAlignment alignment,
                                          double max_dt) {
  const auto pairs = AssociateByTimestamp(gt, est, max_dt);
  if (pairs.size() < 3) {
    return InvalidInput("ATE: " + std::to_string(pairs.size()) + " poses associate within " +
                        std::to_string(max_dt) + " s; at least 3 are needed");
  }
  Eigen::Matrix3Xd src(3, pairs.size()), dst(3, pairs.size());
  for (size_t k = 0; k < pairs.size(); ++k) {
    dst.col(k) = gt[pairs[k].first].translation;
    src.col(k) = est[pairs[k].second].translation;
  }
  const Eigen::Matrix3Xd centred = src.colwise() - src.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(centred * centred.transpose());
  if (svd.singularValues()(1) <= 1e-12 * std::max(1.0, svd.singularValues()(0))) {
    return InvalidInput("ATE: the estimated positions are degenerate (on a line or a point); the alignment is not unique");
  }
  AteResult r;
  r.S = Eigen::umeyama(src, dst, alignment == TrajectoryAlignment::kSim3);
  r.scale = alignment == TrajectoryAlignment::kSim3 ? std::cbrt(r.S.topLeftCorner<3, 3>().determinant()) : 1.0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const Eigen::Vector3d aligned = r.S.topLeftCorner<3, 3>() * src.col(k) + r.S.topRightCorner<3, 1>();
    r.errors_m.push_back((dst.col(k) - aligned).norm());
  }
  r.translation_m = SummarizeErrors(r.errors_m);
  return r;
}

Result<RpeResult> RelativePoseError(const Trajectory& gt, const Trajectory& est, double delta, bool in_seconds,
                                    double max_dt) {
  if (!(delta > 0) || (!in_seconds && delta != std::floor(delta))) {
    return InvalidInput("RPE: delta must be a positive " + std::string(in_seconds ? "number of seconds" : "integer"));
  }
  const auto pairs = AssociateByTimestamp(gt, est, max_dt);
  std::vector<double> trans, rot;
  for (size_t i = 0; i < pairs.size(); ++i) {
    size_t j = i + static_cast<size_t>(delta);
    if (in_seconds) {
      const double t = gt[pairs[i].first].timestamp_s + delta;
      if (t > gt[pairs.back().first].timestamp_s) break;
      const auto later = std::lower_bound(pairs.begin() + i, pairs.end(), t, [&gt](const auto& p, double x) {
        return gt[p.first].timestamp_s < x;
      });
      j = static_cast<size_t>(later - pairs.begin());
      if (j > i + 1 && t - gt[pairs[j - 1].first].timestamp_s < gt[pairs[j].first].timestamp_s - t) --j;
    }
    if (j >= pairs.size()) break;
    const Pose Q = gt[pairs[i].first].pose().inverse() * gt[pairs[j].first].pose();
    const Pose P = est[pairs[i].second].pose().inverse() * est[pairs[j].second].pose();
    const Pose E = Q.inverse() * P;
    trans.push_back(E.translation().norm());
    rot.push_back(RotationAngleDeg(E.linear()));
  }
  if (trans.empty()) return InvalidInput("RPE: no pose pair is " + std::to_string(delta) + (in_seconds ? " s" : " frames") + " apart");
  return RpeResult{SummarizeErrors(trans), SummarizeErrors(rot)};
}

}  // namespace perceptbench::evaluators
