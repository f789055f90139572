// Traces recorded at chosen steps of a run (p14: eps(G) after epoch 1, 2, 5, ...; an online learner's
// error after each episode), summarised over the rows of one (method, group): the mean and the sample
// standard deviation at each step as two line charts, one series per category and "all", a
// "mean (sd)" table, and the metrics at each step over all rows.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

struct TraceSummarySpec {
  std::string trace;    // "eps_g": ids trace_mean_<trace>_<tail>, trace_std_<trace>_<tail>, trace_<trace>_<tail>
  std::string step;     // "epoch": the x axis; table columns "<step>_<n>"
  std::string y_label;  // with its unit
  std::vector<std::pair<int, ValueField>> steps;  // step number -> its field ("eps_g@e010"), increasing
  const LabelField* split = nullptr;              // series and table lines per value of this label...
  std::vector<std::string> split_values;          // ...in this order, then "all"
};

/// Adds the charts, the table and the metrics "<step key>[/<group>]/<method>" and
/// "<step key>_std[/<group>]/<method>" (over all of `rows`, lower is better) for the ok rows `rows` of
/// `method` in `group` ("" = none). Figure and table ids end in "<method>[_<IdSlug(group)>]". Nothing
/// when no row holds any step.
void AddTraceSummary(const TraceSummarySpec& spec, const RowRefs& rows, const std::string& method,
                     const std::string& group, MetricSink* sink, reports::ExperimentReport* report);

/// Every metric name AddTraceSummary reports for `method` in `group` (each step's mean and sd), for
/// PlannedExperiment::MetricNames.
std::vector<std::string> TraceSummaryMetricNames(const TraceSummarySpec& spec, const std::string& method,
                                                 const std::string& group);

/// `s` with every character outside [A-Za-z0-9_] replaced by '_', for table and figure ids.
std::string IdSlug(const std::string& s);

}  // namespace perceptbench::experiments::kit
