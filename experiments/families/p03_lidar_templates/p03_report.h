// The scores the p03 report is built from (p03_aggregate.cpp), shared with the paper's tables
// (p03_paper_tables.cpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/evaluators/classification_metrics.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/p03_lidar_templates/p03_family.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::p03 {

/// The field-segment rows of one (training condition, method) that were not skipped: failed rows
/// count as wrong (predicted "").
struct Group {
  std::vector<std::string> truth, predicted;
  std::vector<int> fold;
  std::vector<double> classify_ms;                               // ok rows, plan order
  std::map<std::string, std::vector<double>> ms_by_class;        // ok rows by true class
};

/// (condition name, method label) of a group.
using GroupKey = std::pair<std::string, std::string>;

struct Scores {
  std::map<GroupKey, Group> groups;
  std::map<GroupKey, evaluators::FoldStats> stats;
  std::map<GroupKey, evaluators::ConfusionMatrix> matrices;
  std::string first_condition;  // the condition the single-condition tables show
};

/// Mean of `v`; 0 when empty.
double MeanOrZero(const std::vector<double>& v);

/// The table `ts` of the paper next to ours (its kind decides the layout); nullopt for a confusion
/// table whose method has no rows. The time ratio also adds its metric "time_ratio/<method>".
std::optional<reports::Table> PaperTable(const TableSpec& ts, const Scores& scores, const P03ReportInput& in,
                                         kit::MetricSink* sink);

}  // namespace perceptbench::experiments::p03
