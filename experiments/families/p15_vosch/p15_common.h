// Shared pieces of the p15 (Kanezaki, Marton, Rusu et al., "Voxelized Shape and Color Histograms for
// RGB-D", IROS 2011 workshop) task families: the methods block (descriptor x classifier entries, each
// a registered ObjectClassifier), accuracy/confusion aggregation and small formatting helpers.
#pragma once

#include <nlohmann/json.hpp>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/spec/config_node.h"
#include "methods/register_builtin.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::p15 {

/// One entry of the `methods:` list: a registered classifier with params, plus the paper's layout
/// coordinates (descriptor column, classifier row) it fills.
struct MethodEntry {
  std::string label;       // row key in results.csv (unique); default = name
  std::string name;        // registered classifier name (methods/register_builtin.cpp)
  std::string descriptor;  // paper's column: GRSD2, C3-HLAC, ConVOSCH, VOSCH (or e.g. VFH for head-to-head)
  std::string classifier;  // paper's row: LSM, SVM (or e.g. NN)
  nlohmann::json params = nlohmann::json::object();
};

/// Reads `methods:`: [{name, label?, descriptor?, classifier?, params?}]; each is created once so an
/// unknown name or bad param fails at planning time, at that list element.
Result<std::vector<MethodEntry>> ReadMethods(const ConfigNode& methods, const Registries& registries);

/// Creates the classifier of `entry` (already validated by ReadMethods).
Result<std::unique_ptr<ObjectClassifier>> CreateMethod(const MethodEntry& entry, const Registries& registries);

/// reports::FormatFixedC (exactly "%.*f" in the C locale), or "n/a" for NaN and infinities.
std::string Fixed(double v, int digits);

/// Fraction of rows (of `method`, passing `keep`) with values["correct"] == 1, in percent; failed rows
/// count as wrong, skipped rows are not counted. NaN when no row matches. *n receives the number of
/// rows counted.
template <class Keep>
double AccuracyPct(const std::vector<reports::ResultRow>& rows, const std::string& method, Keep keep, int* n = nullptr) {
  int count = 0, correct = 0;
  for (const auto& r : rows) {
    if (r.method != method || r.status == reports::RowStatus::kSkipped || !keep(r)) continue;
    ++count;
    if (r.status == reports::RowStatus::kOk) {
      auto it = r.values.find("correct");
      correct += it != r.values.end() && it->second == 1.0;
    }
  }
  if (n) *n = count;
  return count ? 100.0 * correct / count : std::numeric_limits<double>::quiet_NaN();
}

/// Confusion matrix figure of one method over the rows passing `keep` (labels["truth"] vs
/// labels["predicted"]; failed rows land in the last "(none)" column).
template <class Keep>
reports::ConfusionMatrixFigure MakeConfusion(const std::string& id, const std::string& title,
                                             const std::vector<std::string>& labels,
                                             const std::vector<reports::ResultRow>& rows, const std::string& method,
                                             Keep keep) {
  reports::ConfusionMatrixFigure fig;
  fig.id = id;
  fig.title = title;
  fig.labels = labels;
  fig.labels.push_back("(none)");
  fig.counts.assign(fig.labels.size(), std::vector<double>(fig.labels.size(), 0.0));
  auto index = [&](const std::string& l) {
    for (size_t i = 0; i < labels.size(); ++i) {
      if (labels[i] == l) return i;
    }
    return labels.size();
  };
  for (const auto& r : rows) {
    if (r.method != method || r.status == reports::RowStatus::kSkipped || !keep(r)) continue;
    auto t = r.labels.find("truth");
    if (t == r.labels.end()) continue;
    const std::string predicted =
        r.status == reports::RowStatus::kOk && r.labels.count("predicted") ? r.labels.at("predicted") : "";
    fig.counts[index(t->second)][index(predicted)] += 1.0;
  }
  return fig;
}

/// Adds a percentage metric (higher is better) named `name`.
void AddPctMetric(const std::string& name, double value, reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p15
