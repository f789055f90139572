#include "experiments/families/kit/trace_summaries.h"

#include <cctype>

#include "reports/text_format.h"

namespace perceptbench::experiments::kit {

std::string IdSlug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  return out;
}

namespace {

// "[/<group>]/<method>": what a step's metric names end in.
std::string MetricSuffix(const std::string& method, const std::string& group) {
  return (group.empty() ? "" : "/" + group) + "/" + method;
}

}  // namespace

std::vector<std::string> TraceSummaryMetricNames(const TraceSummarySpec& spec, const std::string& method,
                                                 const std::string& group) {
  std::vector<std::string> names;
  for (const auto& step : spec.steps) {
    names.push_back(step.second.key() + MetricSuffix(method, group));
    names.push_back(step.second.key() + "_std" + MetricSuffix(method, group));
  }
  return names;
}

void AddTraceSummary(const TraceSummarySpec& spec, const RowRefs& rows, const std::string& method,
                     const std::string& group, MetricSink* sink, reports::ExperimentReport* report) {
  const std::string& trace = spec.trace;
  const std::string suffix = MetricSuffix(method, group);
  const std::string tail = method + (group.empty() ? "" : "_" + IdSlug(group));
  const std::string of = ", " + method + (group.empty() ? "" : ", " + group);
  reports::LineChartFigure mean_fig, sd_fig;
  mean_fig.id = "trace_mean_" + trace + "_" + tail;
  mean_fig.title = trace + " mean over instances vs " + spec.step + of;
  mean_fig.x_label = spec.step;
  mean_fig.y_label = spec.y_label;
  sd_fig = mean_fig;
  sd_fig.id = "trace_std_" + trace + "_" + tail;
  sd_fig.title = trace + " standard deviation over instances vs " + spec.step + of;
  reports::Table table{"trace_" + trace + "_" + tail,
                       trace + " mean (std) per " + spec.split->key() + " at the recorded " + spec.step + "s, " + method,
                       {spec.split->key()},
                       {}};
  for (const auto& [n, field] : spec.steps) table.columns.push_back(spec.step + "_" + std::to_string(n));
  std::vector<std::string> splits = spec.split_values;
  splits.push_back("all");
  for (const std::string& c : splits) {
    const RowRefs part = c == "all" ? rows : Where(rows, *spec.split, c);
    reports::LineSeries ms{c, {}, {}}, ss{c, {}, {}};
    std::vector<std::string> line{c};
    for (const auto& [n, field] : spec.steps) {
      const auto s = Summarize(part, field);
      line.push_back(s ? reports::FormatFixed(s->mean, 5) + " (" + reports::FormatFixed(s->sd, 5) + ")" : "");
      if (!s) continue;
      ms.x.push_back(n);
      ms.y.push_back(s->mean);
      ss.x.push_back(n);
      ss.y.push_back(s->sd);
      if (c != "all") continue;
      sink->Add(field.key() + suffix, s->mean, reports::Direction::kLowerIsBetter);
      sink->Add(field.key() + "_std" + suffix, s->sd, reports::Direction::kLowerIsBetter);
    }
    if (!ms.x.empty()) {
      mean_fig.series.push_back(ms);
      sd_fig.series.push_back(ss);
    }
    table.rows.push_back(std::move(line));
  }
  if (mean_fig.series.empty()) return;
  report->line_charts.push_back(std::move(mean_fig));
  report->line_charts.push_back(std::move(sd_fig));
  report->tables.push_back(std::move(table));
}

}  // namespace perceptbench::experiments::kit
