#include "experiments/evaluators/localization_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/evaluators/trajectory_metrics.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

bool Meets(const LocalizationError& e, const ConvergenceCriteria& c) {
  return e.translation_m <= c.max_translation_m && e.rotation_deg <= c.max_rotation_deg;
}

}  // namespace

Result<std::vector<LocalizationError>> LocalizationErrorOverTime(const Trajectory& gt, const Trajectory& est,
                                                                 double max_difference_s) {
  if (!(max_difference_s >= 0.0)) return InvalidInput("max_difference_s: must be >= 0");
  std::vector<std::pair<size_t, size_t>> pairs = AssociateByTimestamp(gt, est, max_difference_s);
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  std::vector<LocalizationError> out;
  out.reserve(pairs.size());
  for (const auto& [i, j] : pairs) {
    LocalizationError e;
    e.time_s = est[j].timestamp_s;
    e.translation_m = (gt[i].translation - est[j].translation).norm();
    const Eigen::Quaterniond q = gt[i].rotation.normalized().conjugate() * est[j].rotation.normalized();
    e.rotation_deg = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) * kRadToDeg;
    out.push_back(e);
  }
  return out;
}

Result<LocalizationOutcome> EvaluateConvergence(const std::vector<LocalizationError>& errors,
                                                const ConvergenceCriteria& c) {
  if (errors.empty()) return InvalidInput("localization: no errors to evaluate");
  if (!(c.max_translation_m >= 0.0) || !(c.max_rotation_deg >= 0.0) || !(c.within_s >= 0.0)) {
    return InvalidInput("localization: max_translation_m, max_rotation_deg and within_s must be >= 0");
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    if (!(errors[i].time_s >= errors[i - 1].time_s)) {
      return InvalidInput("localization: error " + std::to_string(i) + " is earlier than the one before");
    }
  }
  LocalizationOutcome out;
  out.frames = errors.size();
  const double t0 = errors.front().time_s;
  out.first_below_s = kNaN;
  for (const LocalizationError& e : errors) {
    if (Meets(e, c)) {
      out.first_below_s = e.time_s - t0;
      break;
    }
  }
  size_t from = errors.size();  // the first index of the final run that meets the criteria
  while (from > 0 && Meets(errors[from - 1], c)) --from;
  if (from == errors.size()) {
    out.converged_s = out.mean_translation_after_m = out.mean_rotation_after_deg = kNaN;
    return out;
  }
  out.converged_s = errors[from].time_s - t0;
  out.success = out.converged_s <= c.within_s;
  double t = 0.0, r = 0.0;
  for (size_t i = from; i < errors.size(); ++i) t += errors[i].translation_m, r += errors[i].rotation_deg;
  out.mean_translation_after_m = t / (errors.size() - from);
  out.mean_rotation_after_deg = r / (errors.size() - from);
  return out;
}

}  // namespace perceptbench::evaluators
