#include "experiments/evaluators/classification_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Status SizeMismatch(const char* what, size_t truth, size_t predicted) {
  return InvalidInput(std::string(what) + ": truth has " + std::to_string(truth) + " samples but predictions have " +
                      std::to_string(predicted));
}

// zero_division = 0 convention: 0 with a flag.
double SafeRatio(double num, double den, bool* undefined) {
  *undefined = den == 0.0;
  return *undefined ? 0.0 : num / den;
}

}  // namespace

int64_t ConfusionMatrix::total() const {
  int64_t t = 0;
  for (const auto& row : counts)
    for (int64_t c : row) t += c;
  return t;
}

Result<double> Accuracy(const std::vector<std::string>& truth, const std::vector<std::string>& predicted) {
  if (truth.size() != predicted.size()) return SizeMismatch("Accuracy", truth.size(), predicted.size());
  if (truth.empty()) return kNaN;
  size_t correct = 0;
  for (size_t i = 0; i < truth.size(); ++i) correct += truth[i] == predicted[i] ? 1 : 0;
  return static_cast<double>(correct) / static_cast<double>(truth.size());
}

Result<ConfusionMatrix> MakeConfusionMatrix(const std::vector<std::string>& labels,
                                            const std::vector<std::string>& truth,
                                            const std::vector<std::string>& predicted) {
  if (truth.size() != predicted.size()) return SizeMismatch("MakeConfusionMatrix", truth.size(), predicted.size());
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (!index.emplace(labels[i], i).second) {
      return InvalidInput("MakeConfusionMatrix: duplicate label '" + labels[i] + "'");
    }
  }
  ConfusionMatrix m;
  m.labels = labels;
  m.counts.assign(labels.size(), std::vector<int64_t>(labels.size() + 1, 0));
  for (size_t s = 0; s < truth.size(); ++s) {
    const auto row = index.find(truth[s]);
    if (row == index.end()) {
      return InvalidInput("MakeConfusionMatrix: sample " + std::to_string(s) + " has true label '" + truth[s] +
                          "' which is not in the label list");
    }
    const auto col = index.find(predicted[s]);
    const size_t j = col == index.end() ? m.other_column() : col->second;
    ++m.counts[row->second][j];
  }
  return m;
}

ClassificationReport MakeClassificationReport(const ConfusionMatrix& matrix) {
  const size_t n = matrix.num_labels();
  ClassificationReport report;
  report.per_class.resize(n);
  int64_t total = 0, trace = 0, total_support = 0;
  for (size_t i = 0; i < n; ++i) {
    ClassScores& c = report.per_class[i];
    c.label = matrix.labels[i];
    const int64_t tp = matrix.counts[i][i];
    for (size_t j = 0; j <= n; ++j) c.support += matrix.counts[i][j];   // row incl. "other"
    for (size_t r = 0; r < n; ++r) c.predicted_count += matrix.counts[r][i];  // column
    const int64_t fp = c.predicted_count - tp;
    const int64_t fn = c.support - tp;
    c.precision = SafeRatio(tp, tp + fp, &c.precision_undefined);
    c.recall = SafeRatio(tp, tp + fn, &c.recall_undefined);
    c.f1 = SafeRatio(2.0 * tp, 2.0 * tp + fp + fn, &c.f1_undefined);
    total += c.support;
    trace += tp;
    total_support += c.support;
  }
  report.accuracy = total == 0 ? kNaN : static_cast<double>(trace) / static_cast<double>(total);

  if (n == 0) {
    report.macro.undefined = true;
  } else {
    for (const ClassScores& c : report.per_class) {
      report.macro.precision += c.precision / n;
      report.macro.recall += c.recall / n;
      report.macro.f1 += c.f1 / n;
    }
  }
  if (total_support == 0) {
    report.weighted.undefined = true;
  } else {
    for (const ClassScores& c : report.per_class) {
      const double w = static_cast<double>(c.support) / static_cast<double>(total_support);
      report.weighted.precision += w * c.precision;
      report.weighted.recall += w * c.recall;
      report.weighted.f1 += w * c.f1;
    }
  }
  return report;
}

Result<double> TopKAccuracy(const std::vector<std::string>& truth,
                            const std::vector<std::vector<std::string>>& ranked_predictions, int k) {
  if (k < 1) return InvalidInput("TopKAccuracy: k = " + std::to_string(k) + " must be >= 1");
  if (truth.size() != ranked_predictions.size()) {
    return SizeMismatch("TopKAccuracy", truth.size(), ranked_predictions.size());
  }
  if (truth.empty()) return kNaN;
  size_t hits = 0;
  for (size_t s = 0; s < truth.size(); ++s) {
    const auto& ranking = ranked_predictions[s];
    const auto end = ranking.begin() + std::min<size_t>(ranking.size(), static_cast<size_t>(k));
    hits += std::find(ranking.begin(), end, truth[s]) != end ? 1 : 0;
  }
  return static_cast<double>(hits) / static_cast<double>(truth.size());
}

FoldStats ComputeFoldStats(const std::vector<int>& fold, const std::vector<std::string>& truth,
                           const std::vector<std::string>& predicted, int num_folds) {
  FoldStats s;
  std::vector<int> n(num_folds, 0), ok(num_folds, 0);
  int total_ok = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const bool correct = truth[i] == predicted[i];
    total_ok += correct;
    if (fold[i] >= 0 && fold[i] < num_folds) {
      ++n[fold[i]];
      ok[fold[i]] += correct;
    }
  }
  for (int f = 0; f < num_folds; ++f) {
    if (n[f] > 0) s.per_fold.push_back(static_cast<double>(ok[f]) / n[f]);
  }
  if (!s.per_fold.empty()) {
    for (double a : s.per_fold) s.mean += a;
    s.mean /= s.per_fold.size();
    for (double a : s.per_fold) s.std += (a - s.mean) * (a - s.mean);
    s.std = std::sqrt(s.std / s.per_fold.size());
  }
  s.pooled = truth.empty() ? 0.0 : static_cast<double>(total_ok) / truth.size();
  return s;
}

double MergedAccuracy(const std::vector<std::string>& truth, const std::vector<std::string>& predicted,
                      const std::set<std::string>& merged) {
  if (truth.empty()) return 0.0;
  auto map = [&](const std::string& l) { return merged.count(l) ? std::string("<merged>") : l; };
  int ok = 0;
  for (size_t i = 0; i < truth.size(); ++i) ok += map(truth[i]) == map(predicted[i]);
  return static_cast<double>(ok) / truth.size();
}

}  // namespace perceptbench::evaluators
