// The report of the p03 family: per (training condition, method) the fold statistics, merged-class
// accuracy, macro F1 and classify time as metrics, the confusion matrices, the paper's tables
// (p03_paper_tables.cpp), a summary over every condition, the domain-gap sweep and the real clouds.
#include <algorithm>
#include <iterator>
#include <optional>

#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p03_lidar_templates/p03_report.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p03 {
namespace {

namespace d = perceptbench::p03;
using reports::Direction;
using reports::FormatFixedC;
using reports::ResultRow;

bool IsRealRow(const ResultRow& r) { return r.trial_id.rfind("real=", 0) == 0; }

// The groups of the field-segment rows (real clouds left out), keyed (condition, method).
std::map<GroupKey, Group> MakeGroups(const std::vector<ResultRow>& rows, const P03Params& params) {
  const P03Rows& f = Rows();
  std::vector<ResultRow> segment_rows;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(segment_rows), [](const ResultRow& r) { return !IsRealRow(r); });
  const kit::RowIndex index(segment_rows, &f.train);
  std::map<GroupKey, Group> groups;
  for (const auto& c : params.conditions) {
    for (const auto& m : params.methods) {
      const kit::RowRefs& ok = index.Ok(m.label, c.name);
      const kit::RowRefs& failed = index.FailedRows(m.label, c.name);
      if (ok.empty() && failed.empty()) continue;
      Group& g = groups[{c.name, m.label}];
      for (const ResultRow* r : ok) {
        g.truth.push_back(f.common.truth.Get(*r));
        g.predicted.push_back(f.common.predicted.Get(*r));
        g.fold.push_back(std::stoi(f.fold.Get(*r)));
        const double ms = *f.common.classify->Get(*r);
        g.classify_ms.push_back(ms);
        g.ms_by_class[f.common.truth.Get(*r)].push_back(ms);
      }
      for (const ResultRow* r : failed) {
        g.truth.push_back(f.common.truth.Get(*r));
        g.predicted.push_back("");
        g.fold.push_back(std::stoi(f.fold.Get(*r)));
      }
    }
  }
  return groups;
}

reports::ConfusionMatrixFigure ConfusionFigure(const std::string& label, const evaluators::ConfusionMatrix& cm) {
  reports::ConfusionMatrixFigure fig;
  fig.id = "confusion_" + label;
  fig.title = "Confusion matrix, " + label + " (rows: truth, columns: inferred; last column: failed)";
  fig.labels = d::UrbanClasses();
  fig.labels.push_back("(none)");
  for (const auto& row : cm.counts) fig.counts.emplace_back(row.begin(), row.end());
  fig.counts.emplace_back(fig.labels.size(), 0.0);
  return fig;
}

// "<method>[/<condition>]": what the headline metrics of a group end in.
std::string GroupSuffix(const P03Params& params, const std::string& condition, const std::string& label) {
  return label + (params.conditions.size() > 1 ? "/" + condition : "");
}

// The headline metrics of a group, in the order ScoreGroups adds them.
constexpr const char* kGroupMetrics[] = {"accuracy", "accuracy_std", "pooled_accuracy", "merged_accuracy", "macro_f1",
                                         "classify_ms"};

// The headline metrics of every group ("<metric>/<method>[/<condition>]"), and the confusion
// matrices as figures when the experiment has one condition.
Status ScoreGroups(const P03Params& params, kit::MetricSink* sink, Scores* scores, reports::ExperimentReport* report) {
  const bool sweep = params.conditions.size() > 1;
  for (const auto& [key, g] : scores->groups) {
    const auto& [condition, label] = key;
    const std::string suffix = GroupSuffix(params, condition, label);
    PB_ASSIGN_OR_RETURN(auto cm, evaluators::MakeConfusionMatrix(d::UrbanClasses(), g.truth, g.predicted));
    const auto cr = evaluators::MakeClassificationReport(cm);
    const evaluators::FoldStats fs = evaluators::ComputeFoldStats(g.fold, g.truth, g.predicted, params.folds);
    scores->stats[key] = fs;
    sink->Add("accuracy/" + suffix, fs.mean, Direction::kHigherIsBetter);
    sink->Add("accuracy_std/" + suffix, fs.std, Direction::kLowerIsBetter);
    sink->Add("pooled_accuracy/" + suffix, fs.pooled, Direction::kHigherIsBetter);
    sink->Add("merged_accuracy/" + suffix, evaluators::MergedAccuracy(g.truth, g.predicted, MergedClasses()),
              Direction::kHigherIsBetter);
    sink->Add("macro_f1/" + suffix, cr.macro.f1, Direction::kHigherIsBetter);
    sink->AddMedianTiming("classify_ms/" + suffix, g.classify_ms);
    if (!sweep) report->confusion_matrices.push_back(ConfusionFigure(label, cm));
    scores->matrices[key] = std::move(cm);
  }
  return Status::Ok();
}

// Every method, every condition: the headline numbers in one table.
reports::Table SummaryTable(const P03Params& params, const Scores& scores) {
  reports::Table table{"summary",
                       "Accuracy per method and training condition (fold mean (std), pooled, merged trunk+pole+sign)",
                       {"method", "training", "accuracy", "std", "pooled", "merged", "median ms / segment"},
                       {}};
  for (const auto& c : params.conditions) {
    for (const auto& m : params.methods) {
      auto it = scores.groups.find({c.name, m.label});
      if (it == scores.groups.end()) continue;
      const auto& fs = scores.stats.at({c.name, m.label});
      const double merged = evaluators::MergedAccuracy(it->second.truth, it->second.predicted, MergedClasses());
      const double median_ms = it->second.classify_ms.empty() ? 0.0 : evaluators::Median(it->second.classify_ms);
      table.rows.push_back({m.label, c.name, FormatFixedC(fs.mean, 3), FormatFixedC(fs.std, 3),
                            FormatFixedC(fs.pooled, 3), FormatFixedC(merged, 3), FormatFixedC(median_ms, 2)});
    }
  }
  return table;
}

// The fold-mean accuracy of (condition, method), when it has rows.
std::optional<double> MeanAccuracy(const Scores& scores, const std::string& condition, const std::string& method) {
  auto it = scores.stats.find({condition, method});
  if (it == scores.stats.end()) return std::nullopt;
  return it->second.mean;
}

// CAD-trained accuracy vs the gap, per method, with the field-trained accuracy as a flat line; and the
// same numbers as a table with the drop at the largest gap.
void GapSweep(const P03Params& params, const Scores& scores, reports::ExperimentReport* report) {
  reports::LineChartFigure chart;
  chart.id = "accuracy_vs_gap";
  chart.title = "CAD-trained accuracy (fold mean) vs size of the field-vs-CAD gap; flat lines: field-trained";
  chart.x_label = "gap (0 = templates drawn like the field data, 1 = clean CAD domain)";
  chart.y_label = "accuracy";
  reports::Table table{"gap_sweep", "Accuracy (fold mean) per method vs gap; drop = field-trained minus CAD-trained",
                       {"method", "field-trained"}, {}};
  std::vector<double> xs;
  for (const auto& c : params.conditions) {
    if (!c.cad) continue;
    xs.push_back(c.gap_value);
    table.columns.push_back("gap " + FormatFixedC(c.gap_value, 2));
  }
  table.columns.push_back("drop at largest gap");
  for (const auto& m : params.methods) {
    reports::LineSeries s;
    s.name = m.label;
    const std::optional<double> field = MeanAccuracy(scores, "field", m.label);
    std::vector<std::string> row = {m.label, field ? FormatFixedC(*field, 3) : ""};
    double last = 0;
    for (const auto& c : params.conditions) {
      if (!c.cad) continue;
      const std::optional<double> acc = MeanAccuracy(scores, c.name, m.label);
      row.push_back(acc ? FormatFixedC(*acc, 3) : "");
      if (!acc) continue;
      s.x.push_back(c.gap_value);
      s.y.push_back(*acc);
      last = *acc;
    }
    row.push_back(field && !s.y.empty() ? FormatFixedC(*field - last, 3) : "");
    table.rows.push_back(std::move(row));
    if (!s.x.empty()) chart.series.push_back(std::move(s));
    if (field && !xs.empty()) {
      reports::LineSeries ref;
      ref.name = m.label + " (field-trained)";
      ref.x = {*std::min_element(xs.begin(), xs.end()), *std::max_element(xs.begin(), xs.end())};
      ref.y = {*field, *field};
      chart.series.push_back(std::move(ref));
    }
  }
  report->line_charts.push_back(std::move(chart));
  report->tables.push_back(std::move(table));
}

// The real clouds' line: cloud, truth, points and extents (from any row that has them), then each
// method's prediction (or its row status), and the last failure's message.
std::vector<std::string> RealCloudLine(const RealCloudSpec& rc, const std::vector<MethodSpec>& methods,
                                       const kit::RowRefs& real_rows) {
  const P03Rows& f = Rows();
  const kit::RowRefs mine = kit::Where(real_rows, f.segment, rc.name);
  std::string note;
  std::vector<std::string> row = {rc.name, rc.label, "", ""};
  for (const ResultRow* r : mine) {
    if (!f.extent_x_m.Get(*r)) continue;
    row[2] = FormatFixedC(*f.common.points.Get(*r), 0);
    row[3] = FormatFixedC(*f.extent_x_m.Get(*r), 2) + " " + FormatFixedC(*f.extent_y_m.Get(*r), 2) + " " +
             FormatFixedC(*f.extent_z_m.Get(*r), 2);
  }
  for (const auto& m : methods) {
    std::string cell = "(no row)";
    for (const ResultRow* r : mine) {
      if (r->method != m.label) continue;
      if (r->status == reports::RowStatus::kOk) {
        cell = f.common.predicted.Get(*r);
      } else {
        cell = reports::ToString(r->status);
        note = r->message;
      }
    }
    row.push_back(cell);
  }
  row.push_back(note);
  return row;
}

reports::Table RealCloudsTable(const P03Params& params, const std::vector<ResultRow>& rows) {
  reports::Table table{"real_clouds", "Sanity check: real outdoor clouds (PCL test data) classified",
                       {"cloud", "truth", "points", "extent x y z (m)"}, {}};
  for (const auto& m : params.methods) table.columns.push_back(m.label);
  table.columns.push_back("note");
  kit::RowRefs real_rows;
  for (const auto& r : rows) {
    if (IsRealRow(r)) real_rows.push_back(&r);
  }
  for (const auto& rc : params.real_clouds) table.rows.push_back(RealCloudLine(rc, params.methods, real_rows));
  return table;
}

}  // namespace

std::vector<std::string> P03MetricNames(const P03Params& params) {
  std::vector<std::string> names;
  for (const auto& c : params.conditions) {
    for (const auto& m : params.methods) {
      for (const char* metric : kGroupMetrics) names.push_back(std::string(metric) + "/" + GroupSuffix(params, c.name, m.label));
    }
  }
  for (const TableSpec& ts : params.tables) {
    if (ts.kind != "time_ratio") continue;
    for (const auto& m : ts.methods) names.push_back("time_ratio/" + m);  // TimeRatioTable
  }
  return names;
}

Status AggregateP03Rows(const std::vector<ResultRow>& rows, const P03ReportInput& in,
                        reports::ExperimentReport* report) {
  const P03Params& params = *in.params;
  kit::MetricSink sink(report);
  Scores scores;
  scores.groups = MakeGroups(rows, params);
  scores.first_condition = params.conditions.front().name;
  PB_RETURN_IF_ERROR(ScoreGroups(params, &sink, &scores, report));
  for (const TableSpec& ts : params.tables) {
    if (auto table = PaperTable(ts, scores, in, &sink)) report->tables.push_back(std::move(*table));
  }
  report->tables.push_back(SummaryTable(params, scores));
  if (params.conditions.size() > 1) GapSweep(params, scores, report);
  if (!params.real_clouds.empty()) report->tables.push_back(RealCloudsTable(params, rows));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p03
