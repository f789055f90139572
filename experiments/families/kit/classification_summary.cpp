#include "experiments/families/kit/classification_summary.h"

#include <map>
#include <utility>

#include "experiments/evaluators/timing_stats.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::kit {

ScoredLabels CollectScored(const std::vector<reports::ResultRow>& rows, const std::string& method,
                           const LabelField& truth, const LabelField& predicted,
                           const std::function<bool(const reports::ResultRow&)>& keep) {
  ScoredLabels out;
  for (const auto& r : rows) {
    if (r.method != method || r.status == reports::RowStatus::kSkipped || (keep && !keep(r))) continue;
    out.truth.push_back(truth.Get(r));
    out.predicted.push_back(r.status == reports::RowStatus::kOk ? predicted.Get(r) : "");
  }
  return out;
}

reports::ConfusionMatrixFigure ConfusionFigure(const std::string& id, const std::string& title,
                                               const evaluators::ConfusionMatrix& matrix) {
  reports::ConfusionMatrixFigure fig;
  fig.id = id;
  fig.title = title;
  fig.labels = matrix.labels;
  fig.labels.push_back("(none)");
  for (const auto& row : matrix.counts) fig.counts.emplace_back(row.begin(), row.end());
  fig.counts.emplace_back(fig.labels.size(), 0.0);  // no true "(none)" class: keep the matrix square
  return fig;
}

reports::Table PerClassTable(const std::string& id, const std::string& title,
                             const evaluators::ClassificationReport& report) {
  using reports::FormatFixedC;
  reports::Table table{id, title, {"class", "precision", "recall", "f1", "support"}, {}};
  for (const auto& c : report.per_class) {
    table.rows.push_back({c.label, FormatFixedC(c.precision, 4), FormatFixedC(c.recall, 4), FormatFixedC(c.f1, 4),
                          std::to_string(c.support)});
  }
  return table;
}

reports::BarChartFigure StageTimesChart(const std::string& id, const std::string& title, const RowRefs& ok_rows) {
  std::map<std::string, std::vector<double>> stage_ms;
  for (const reports::ResultRow* r : ok_rows) {
    for (const auto& [stage, ms] : r->timings_ms) stage_ms[stage].push_back(ms);
  }
  reports::BarChartFigure bars;
  bars.id = id;
  bars.title = title;
  bars.value_label = "ms";
  for (const auto& [stage, values] : stage_ms) {
    bars.labels.push_back(stage);
    bars.values.push_back(evaluators::Median(values));
    bars.upper.push_back(evaluators::P90(values));
  }
  return bars;
}

}  // namespace perceptbench::experiments::kit
