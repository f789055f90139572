#include "experiments/evaluators/pose_recall.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::vector<double> NumpyArange(double start, double stop, double step) {
  std::vector<double> out;
  if (!(step != 0.0) || !std::isfinite(start) || !std::isfinite(stop) || !std::isfinite(step)) return out;
  const double len = std::ceil((stop - start) / step);
  if (!(len > 0.0)) return out;
  const size_t n = static_cast<size_t>(len);
  out.reserve(n);
  // numpy's DOUBLE_fill: x0 = start, x1 = start + step, then x_i = start + i * (x1 - x0).
  const double delta = (start + step) - start;
  for (size_t i = 0; i < n; ++i) out.push_back(i == 1 ? start + step : start + static_cast<double>(i) * delta);
  return out;
}

std::vector<double> BopMssdThresholds() { return NumpyArange(0.05, 0.51, 0.05); }
std::vector<double> BopMspdThresholds() { return NumpyArange(5, 51, 5); }
std::vector<double> BopVsdTaus() { return NumpyArange(0.05, 0.51, 0.05); }
std::vector<double> BopVsdThresholds() { return NumpyArange(0.05, 0.51, 0.05); }

double NormalizeByDiameter(double error_m, double diameter_m) {
  return diameter_m > 0.0 ? error_m / diameter_m : kNaN;
}

double NormalizeByImageWidth(double error_px, int image_width_px) {
  return image_width_px > 0 ? error_px * 640.0 / static_cast<double>(image_width_px) : kNaN;
}

double RecallAtThreshold(const std::vector<double>& errors, double threshold) {
  if (errors.empty()) return kNaN;
  const size_t correct = std::count_if(errors.begin(), errors.end(), [&](double e) { return e < threshold; });
  return static_cast<double>(correct) / static_cast<double>(errors.size());
}

double AverageRecall(const std::vector<double>& errors, const std::vector<double>& thresholds) {
  if (errors.empty() || thresholds.empty()) return kNaN;
  double sum = 0.0;
  for (double th : thresholds) sum += RecallAtThreshold(errors, th);
  return sum / static_cast<double>(thresholds.size());
}

Result<double> AverageRecallVsd(const std::vector<std::vector<double>>& vsd_errors,
                                const std::vector<double>& thresholds) {
  if (vsd_errors.empty() || thresholds.empty()) return kNaN;
  const size_t num_taus = vsd_errors.front().size();
  for (size_t t = 0; t < vsd_errors.size(); ++t) {
    if (vsd_errors[t].size() != num_taus) {
      return InvalidInput("AverageRecallVsd: target " + std::to_string(t) + " has " +
                          std::to_string(vsd_errors[t].size()) + " VSD errors, target 0 has " +
                          std::to_string(num_taus));
    }
  }
  if (num_taus == 0) return kNaN;
  double sum = 0.0;
  std::vector<double> column(vsd_errors.size());
  for (size_t k = 0; k < num_taus; ++k) {
    for (size_t t = 0; t < vsd_errors.size(); ++t) column[t] = vsd_errors[t][k];
    for (double th : thresholds) sum += RecallAtThreshold(column, th);
  }
  return sum / static_cast<double>(num_taus * thresholds.size());
}

Result<PoseMatches> MatchPosesGreedy(const std::vector<ScoredEstimate>& estimates, size_t num_gt,
                                     const std::vector<bool>& gt_valid, double threshold, int max_estimates) {
  if (!gt_valid.empty() && gt_valid.size() != num_gt) {
    return InvalidInput("MatchPosesGreedy: gt_valid has " + std::to_string(gt_valid.size()) + " entries for " +
                        std::to_string(num_gt) + " GT poses");
  }
  for (size_t e = 0; e < estimates.size(); ++e) {
    if (estimates[e].errors_to_gt.size() != num_gt) {
      return InvalidInput("MatchPosesGreedy: estimate " + std::to_string(e) + " has " +
                          std::to_string(estimates[e].errors_to_gt.size()) + " errors for " + std::to_string(num_gt) +
                          " GT poses");
    }
  }
  std::vector<size_t> order(estimates.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return estimates[a].score > estimates[b].score; });
  if (max_estimates > 0 && order.size() > static_cast<size_t>(max_estimates)) order.resize(max_estimates);

  PoseMatches m;
  m.estimate_of_gt.assign(num_gt, -1);
  m.error_of_gt.assign(num_gt, kInf);
  for (size_t e : order) {
    int best_gt = -1;
    double best_error = threshold;  // strict: error < threshold, then strictly smaller than the best so far
    for (size_t g = 0; g < num_gt; ++g) {
      const bool valid = gt_valid.empty() || gt_valid[g];
      if (!valid || m.estimate_of_gt[g] >= 0) continue;
      const double err = estimates[e].errors_to_gt[g];
      if (err < best_error) {
        best_gt = static_cast<int>(g);
        best_error = err;
      }
    }
    if (best_gt >= 0) {
      m.estimate_of_gt[best_gt] = static_cast<int>(e);
      m.error_of_gt[best_gt] = best_error;
    }
  }
  return m;
}

}  // namespace perceptbench::evaluators
