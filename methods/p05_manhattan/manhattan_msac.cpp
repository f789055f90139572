#include "methods/p05_manhattan/manhattan_msac.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "datasets/core/check.h"
#include "datasets/core/rng.h"

namespace perceptbench::p05 {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

bool FiniteVector(const Eigen::Vector3f& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// Sums of e (radians) and inlier counts over pixels [begin, end). The float sum vectorises because
// this file is compiled with -fassociative-math (CMakeLists.txt): the order of the additions is
// the compiler's, fixed for a build, so results stay deterministic.
void ScoreRange(const ScoringSet& set, const float (&a)[9], float cos_t, size_t begin, size_t end, double* err_rad,
                int64_t* inliers) {
  const float* nx = set.nx.data();
  const float* ny = set.ny.data();
  const float* nz = set.nz.data();
  float err = 0.0f;
  int32_t count = 0;
  for (size_t i = begin; i < end; ++i) {
    const float d0 = std::fabs(nx[i] * a[0] + ny[i] * a[1] + nz[i] * a[2]);
    const float d1 = std::fabs(nx[i] * a[3] + ny[i] * a[4] + nz[i] * a[5]);
    const float d2 = std::fabs(nx[i] * a[6] + ny[i] * a[7] + nz[i] * a[8]);
    const float c01 = d0 > d1 ? d0 : d1;
    const float c = c01 > d2 ? c01 : d2;
    // e = acos(c) = 2 asin(s), s = sqrt((1 - c) / 2); asin(s) = s (1 + h/6 + 3h^2/40 + 5h^3/112), h = s^2.
    const float h0 = 0.5f * (1.0f - c);
    const float h = h0 > 0.0f ? h0 : 0.0f;
    const float e = 2.0f * std::sqrt(h) * (1.0f + h * (1.0f / 6.0f + h * (3.0f / 40.0f + h * (5.0f / 112.0f))));
    const bool in = c >= cos_t;
    err += in ? e : 0.0f;
    count += in ? 1 : 0;
  }
  *err_rad += err;
  *inliers += count;
}

}  // namespace

std::optional<Eigen::Matrix3d> HypothesisFromPixels(const Eigen::Vector3d& a, const Eigen::Vector3d& B1,
                                                    const Eigen::Vector3d& B2, double min_n2_norm_m) {
  const Eigen::Vector3d d = B2 - B1;
  const Eigen::Vector3d n2 = d - a * a.dot(d);
  const double norm = n2.norm();
  if (!(norm >= min_n2_norm_m) || !(norm > 0.0)) return std::nullopt;
  Eigen::Matrix3d axes;
  axes.col(0) = a.normalized();
  axes.col(1) = n2 / norm;
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  return axes;
}

double AxisErrorRad(const Eigen::Vector3d& n, const Eigen::Matrix3d& axes) {
  const double c = (axes.transpose() * n).cwiseAbs().maxCoeff();
  return std::acos(std::min(1.0, c));
}

ScoringSet CollectValidPixels(const OrientedGrid& grid) {
  ScoringSet set;
  const size_t n = std::min(grid.points.size(), grid.normals.size());
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = grid.points[i];
    const Eigen::Vector3f& q = grid.normals[i];
    if (!FiniteVector(p) || !FiniteVector(q)) continue;
    const float norm = q.norm();
    if (!(norm > 1e-6f)) continue;
    set.nx.push_back(q.x() / norm);
    set.ny.push_back(q.y() / norm);
    set.nz.push_back(q.z() / norm);
    set.points.push_back(p);
    set.pixel.push_back(static_cast<uint32_t>(i));
  }
  return set;
}

double HypothesisScore::Cost(Scorer scorer, size_t pixels, const ScoringParams& params) const {
  const double outliers = double(pixels) - double(inliers);
  switch (scorer) {
    case Scorer::kRansac:
      return -double(inliers);
    case Scorer::kMsac:
      return inlier_error_deg + outliers * params.threshold_deg;
    case Scorer::kVariant:
      return inlier_error_deg + outliers * params.outlier_multiplier * params.threshold_deg;
  }
  return 0.0;
}

HypothesisScore ScoreHypothesis(const ScoringSet& set, const Eigen::Matrix3d& axes, const ScoringParams& params) {
  float a[9];
  for (int k = 0; k < 3; ++k) {
    for (int r = 0; r < 3; ++r) a[3 * k + r] = static_cast<float>(axes(r, k));
  }
  const float cos_t = static_cast<float>(std::cos(params.threshold_deg / kDegPerRad));
  constexpr size_t kBlock = 4096;  // float lane sums stay short; blocks add up in double
  double err_rad = 0.0;
  HypothesisScore score;
  for (size_t begin = 0; begin < set.size(); begin += kBlock) {
    ScoreRange(set, a, cos_t, begin, std::min(set.size(), begin + kBlock), &err_rad, &score.inliers);
  }
  score.inlier_error_deg = err_rad * kDegPerRad;
  return score;
}

std::vector<std::vector<BudgetBest>> BestAtBudgets(const ScoringSet& set, const std::vector<int>& budgets,
                                                   const std::vector<Scorer>& scorers, const ScoringParams& params,
                                                   double min_n2_norm_m, uint64_t seed) {
  PB_CHECK(set.size() > 0) << "BestAtBudgets: no valid pixels";
  for (size_t b = 0; b < budgets.size(); ++b) {
    PB_CHECK(budgets[b] > 0 && (b == 0 || budgets[b] > budgets[b - 1])) << "budgets must be ascending and positive";
  }
  std::vector<std::vector<BudgetBest>> result(scorers.size());
  std::vector<BudgetBest> best(scorers.size());
  Rng rng(seed);
  std::uniform_int_distribution<size_t> pick(0, set.size() - 1);
  size_t next_budget = 0;
  const int last = budgets.empty() ? 0 : budgets.back();
  for (int draw = 1; draw <= last; ++draw) {
    const size_t ia = pick(rng), ib1 = pick(rng), ib2 = pick(rng);
    const Eigen::Vector3d a(set.nx[ia], set.ny[ia], set.nz[ia]);
    const std::optional<Eigen::Matrix3d> axes =
        HypothesisFromPixels(a, set.points[ib1].cast<double>(), set.points[ib2].cast<double>(), min_n2_norm_m);
    if (axes) {
      const HypothesisScore score = ScoreHypothesis(set, *axes, params);
      for (size_t s = 0; s < scorers.size(); ++s) {
        const double cost = score.Cost(scorers[s], set.size(), params);
        if (!best[s].found || cost < best[s].cost) {
          best[s].found = true;
          best[s].axes = *axes;
          best[s].score = score;
          best[s].cost = cost;
        }
      }
    }
    if (draw == budgets[next_budget]) {
      for (size_t s = 0; s < scorers.size(); ++s) {
        best[s].budget = draw;
        result[s].push_back(best[s]);
      }
      ++next_budget;
    }
  }
  return result;
}

Eigen::Matrix3d StableAxes(const Eigen::Matrix3d& axes, const ManhattanPrior& prior) {
  const Eigen::Vector3d up = prior.up_camera.normalized();
  int z = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(axes.col(k).dot(up)) > std::abs(axes.col(z).dot(up))) z = k;
  }
  Eigen::Vector3d Z = axes.col(z);
  if (Z.dot(up) < 0.0) Z = -Z;
  const Eigen::Vector3d x_ref =
      prior.previous_R_cam_world ? Eigen::Vector3d(prior.previous_R_cam_world->col(0)) : Eigen::Vector3d::UnitX();
  Eigen::Vector3d X = Eigen::Vector3d::Zero();
  double best = -2.0;
  for (int k = 0; k < 3; ++k) {
    if (k == z) continue;
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d candidate = sign * axes.col(k);
      if (candidate.dot(x_ref) > best) {
        best = candidate.dot(x_ref);
        X = candidate;
      }
    }
  }
  Eigen::Matrix3d R;
  R.col(0) = X;
  R.col(1) = Z.cross(X);
  R.col(2) = Z;
  return R;
}

std::vector<ManhattanLabel> LabelPixels(const OrientedGrid& grid, const Eigen::Matrix3d& R_cam_world,
                                        double threshold_deg) {
  std::vector<ManhattanLabel> labels(grid.size(), ManhattanLabel::kNone);
  const Eigen::Matrix3f Rt = R_cam_world.transpose().cast<float>();
  const float cos_t = static_cast<float>(std::cos(threshold_deg / kDegPerRad));
  const size_t n = std::min({labels.size(), grid.points.size(), grid.normals.size()});
  for (size_t i = 0; i < n; ++i) {
    if (!FiniteVector(grid.points[i]) || !FiniteVector(grid.normals[i])) continue;
    const float norm = grid.normals[i].norm();
    if (!(norm > 1e-6f)) continue;
    const Eigen::Vector3f world = Rt * (grid.normals[i] / norm);  // de-rotated normal
    Eigen::Index k = 0;
    const float c = world.cwiseAbs().maxCoeff(&k);
    if (c >= cos_t) labels[i] = static_cast<ManhattanLabel>(1 + k);
  }
  return labels;
}

}  // namespace perceptbench::p05
