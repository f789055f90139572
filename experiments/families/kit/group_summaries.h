// Per-(method, group) summaries most families report: a table of field means with the headline
// metrics they give, and mean-vs-x curves over groups (a sweep value, a noise level).
#pragma once

#include <string>
#include <vector>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// A field whose mean is a headline metric, with the direction that is better.
struct Headline {
  const ValueField* field;
  reports::Direction direction;
};

/// Table `id` with one line per (method, group): method, group ("all" for ""), rows_ok, rows_failed,
/// the mean of each headline field (4 decimals) and of `timing` (2 decimals); each mean is also the
/// metric "<field>/[<group>/]<method>". Methods and groups in the given order.
reports::Table MeansByMethodAndGroup(const std::string& id, const std::string& title, const RowIndex& index,
                                     const std::vector<std::string>& methods, const std::vector<std::string>& groups,
                                     const std::vector<Headline>& headlines, const TimingField& timing,
                                     MetricSink* sink);

/// Every metric name MeansByMethodAndGroup reports for these methods, groups and headlines (a name
/// is left out of a report when its rows hold no value), for PlannedExperiment::MetricNames.
std::vector<std::string> MeansMetricNames(const std::vector<std::string>& methods, const std::vector<std::string>& groups,
                                          const std::vector<Headline>& headlines);

/// One line chart per field: for each method a series of (x, mean of the field over the group's ok
/// rows) with x read from the group's first row (`x_field`), sorted by x. Id "<id_prefix><field>",
/// title "<field><title_tail>". Charts without any point are left out.
std::vector<reports::LineChartFigure> MeanCurvesOverGroups(const RowIndex& index,
                                                           const std::vector<std::string>& methods,
                                                           const std::vector<const ValueField*>& fields,
                                                           const ValueField& x_field, const std::string& id_prefix,
                                                           const std::string& title_tail, const std::string& x_label);

}  // namespace perceptbench::experiments::kit
