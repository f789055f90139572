// The aggregation pieces of every classification family: the scored (truth, predicted) pairs of one
// method, its confusion-matrix figure, its per-class precision/recall/F1 table and its per-stage time
// chart. Families choose the rows (a condition, a fold, a noise level) and the ids and titles.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "experiments/evaluators/classification_metrics.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/row_schema.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// Parallel truth / predicted labels, one pair per scored row.
struct ScoredLabels {
  std::vector<std::string> truth;
  std::vector<std::string> predicted;  // "" for a failed row (the "other / rejected" column)
};

/// The scored rows of `method` that pass `keep` (default: all): ok rows with their prediction, failed
/// rows as "" (they count as wrong); skipped rows are left out.
ScoredLabels CollectScored(const std::vector<reports::ResultRow>& rows, const std::string& method,
                           const LabelField& truth, const LabelField& predicted,
                           const std::function<bool(const reports::ResultRow&)>& keep = nullptr);

/// The figure of `matrix`: rows truth, columns predicted, the last column "(none)" for failed or
/// rejected samples; a zero "(none)" row keeps it square.
reports::ConfusionMatrixFigure ConfusionFigure(const std::string& id, const std::string& title,
                                               const evaluators::ConfusionMatrix& matrix);

/// One line per class: class, precision, recall, f1 (4 decimals), support.
reports::Table PerClassTable(const std::string& id, const std::string& title,
                             const evaluators::ClassificationReport& report);

/// Per timing key of `ok_rows` (as the methods report their stages): the median and a p90 whisker,
/// in milliseconds, keys sorted. Empty `labels` when no row has a timing.
reports::BarChartFigure StageTimesChart(const std::string& id, const std::string& title, const RowRefs& ok_rows);

}  // namespace perceptbench::experiments::kit
