#include "experiments/evaluators/curve_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace perceptbench::evaluators {
namespace {

// Cumulative (threshold, TP, FP) at each distinct score, scores visited in decreasing order
// (sklearn _binary_clf_curve).
struct Step {
  double threshold;
  size_t tp;
  size_t fp;
};

Status CheckScores(const char* fn, const std::vector<double>& scores, const std::vector<bool>& is_positive) {
  if (scores.size() != is_positive.size()) {
    return InvalidInput(std::string(fn) + ": " + std::to_string(scores.size()) + " scores but " +
                        std::to_string(is_positive.size()) + " labels");
  }
  for (size_t i = 0; i < scores.size(); ++i) {
    if (std::isnan(scores[i])) return InvalidInput(std::string(fn) + ": scores[" + std::to_string(i) + "] is NaN");
  }
  return Status::Ok();
}

std::vector<Step> BinaryCurve(const std::vector<double>& scores, const std::vector<bool>& is_positive) {
  std::vector<size_t> order(scores.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] > scores[b]; });
  std::vector<Step> steps;
  size_t tp = 0, fp = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    if (is_positive[order[k]]) {
      ++tp;
    } else {
      ++fp;
    }
    const bool last_of_score = k + 1 == order.size() || scores[order[k + 1]] != scores[order[k]];
    if (last_of_score) steps.push_back({scores[order[k]], tp, fp});
  }
  return steps;
}

}  // namespace

Result<double> TrapezoidArea(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) {
    return InvalidInput("TrapezoidArea: " + std::to_string(x.size()) + " x values but " + std::to_string(y.size()) +
                        " y values");
  }
  if (x.size() < 2) return InvalidInput("TrapezoidArea: needs at least 2 points");
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      return InvalidInput("TrapezoidArea: point " + std::to_string(i) + " is not finite");
    }
  }
  bool increasing = true, decreasing = true;
  for (size_t i = 1; i < x.size(); ++i) {
    increasing = increasing && x[i] >= x[i - 1];
    decreasing = decreasing && x[i] <= x[i - 1];
  }
  if (!increasing && !decreasing) return InvalidInput("TrapezoidArea: x is neither increasing nor decreasing");
  double area = 0.0;
  for (size_t i = 1; i < x.size(); ++i) area += (x[i] - x[i - 1]) * (y[i] + y[i - 1]) * 0.5;
  return increasing ? area : -area;
}

Result<RocCurve> ComputeRoc(const std::vector<double>& scores, const std::vector<bool>& is_positive) {
  PB_RETURN_IF_ERROR(CheckScores("ComputeRoc", scores, is_positive));
  RocCurve roc;
  roc.num_positive = static_cast<size_t>(std::count(is_positive.begin(), is_positive.end(), true));
  roc.num_negative = is_positive.size() - roc.num_positive;
  if (roc.num_positive == 0 || roc.num_negative == 0) {
    return InvalidInput("ComputeRoc: needs both positive and negative samples (" + std::to_string(roc.num_positive) +
                        " positive, " + std::to_string(roc.num_negative) + " negative)");
  }
  const double P = static_cast<double>(roc.num_positive), N = static_cast<double>(roc.num_negative);
  roc.points.push_back({std::numeric_limits<double>::infinity(), 0.0, 0.0});
  for (const Step& s : BinaryCurve(scores, is_positive)) {
    roc.points.push_back({s.threshold, static_cast<double>(s.fp) / N, static_cast<double>(s.tp) / P});
  }
  std::vector<double> fpr, tpr;
  for (const RocPoint& p : roc.points) {
    fpr.push_back(p.false_positive_rate);
    tpr.push_back(p.true_positive_rate);
  }
  PB_ASSIGN_OR_RETURN(roc.auc, TrapezoidArea(fpr, tpr));
  return roc;
}

Result<PrecisionRecallCurve> ComputePrecisionRecall(const std::vector<double>& scores,
                                                    const std::vector<bool>& is_positive) {
  PB_RETURN_IF_ERROR(CheckScores("ComputePrecisionRecall", scores, is_positive));
  PrecisionRecallCurve pr;
  pr.num_positive = static_cast<size_t>(std::count(is_positive.begin(), is_positive.end(), true));
  if (pr.num_positive == 0) {
    return InvalidInput("ComputePrecisionRecall: no positive sample, recall is undefined (" +
                        std::to_string(scores.size()) + " samples)");
  }
  const double P = static_cast<double>(pr.num_positive);
  double previous_recall = 0.0;
  for (const Step& s : BinaryCurve(scores, is_positive)) {
    PrPoint p;
    p.threshold = s.threshold;
    p.precision = static_cast<double>(s.tp) / static_cast<double>(s.tp + s.fp);  // tp + fp >= 1 at every step
    p.recall = static_cast<double>(s.tp) / P;
    pr.average_precision += (p.recall - previous_recall) * p.precision;
    previous_recall = p.recall;
    pr.points.push_back(p);
  }
  return pr;
}

}  // namespace perceptbench::evaluators
