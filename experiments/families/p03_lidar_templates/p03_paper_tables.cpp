// The p03 paper's tables next to ours, one function per `tables:` kind: confusion matrices (Tables I-III,
// VI, VIII-X, XIII), accuracy grids (IV, XI), times per class (V, XII), the CAD / field time ratio
// (V vs XII), template counts (VII) and class counts (Sec. V-A).
#include <algorithm>

#include "experiments/families/p03_lidar_templates/p03_report.h"
#include "experiments/protocols/stratified_folds.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p03 {
namespace {

namespace d = perceptbench::p03;
using reports::FormatFixedC;

const std::vector<std::string>& Classes() { return d::UrbanClasses(); }

std::optional<reports::Table> ConfusionTable(const TableSpec& ts, const Scores& scores) {
  auto it = scores.matrices.find({scores.first_condition, ts.method});
  if (it == scores.matrices.end()) return std::nullopt;
  const auto& cm = it->second;
  const auto& classes = Classes();
  reports::Table table{ts.id, ts.title, {"truth \\ inferred"}, {}};
  for (const auto& c : classes) table.columns.push_back(c);
  if (!ts.paper.empty()) {
    for (const auto& c : classes) table.columns.push_back("paper " + c);
  }
  table.columns.insert(table.columns.end(), {"recall ours", "recall paper", "recall diff"});
  for (size_t i = 0; i < classes.size(); ++i) {
    std::vector<std::string> row = {classes[i]};
    int64_t n = 0;
    for (size_t j = 0; j <= classes.size(); ++j) n += cm.counts[i][j];
    for (size_t j = 0; j < classes.size(); ++j) row.push_back(std::to_string(cm.counts[i][j]));
    double paper_n = 0, paper_tp = 0;
    if (!ts.paper.empty()) {
      for (size_t j = 0; j < classes.size(); ++j) {
        const double v = ts.paper[i][j].value_or(0);
        row.push_back(FormatFixedC(v, 0));
        paper_n += v;
        if (i == j) paper_tp = v;
      }
    }
    const double ours = n ? static_cast<double>(cm.counts[i][i]) / n : 0.0;
    row.push_back(FormatFixedC(ours, 2));
    if (paper_n > 0) {
      row.push_back(FormatFixedC(paper_tp / paper_n, 2));
      row.push_back(FormatFixedC(ours - paper_tp / paper_n, 2));
    } else {
      row.insert(row.end(), {"", ""});
    }
    table.rows.push_back(std::move(row));
  }
  const evaluators::FoldStats& fs = scores.stats.at({scores.first_condition, ts.method});
  std::vector<std::string> acc(table.columns.size(), "");
  acc[0] = "accuracy (fold mean (std) / pooled)";
  acc[1] = FormatFixedC(fs.mean, 2) + " (" + FormatFixedC(fs.std, 2) + ") / " + FormatFixedC(fs.pooled, 2);
  if (!ts.paper.empty() && ts.paper_accuracy) acc[1 + classes.size()] = FormatFixedC(*ts.paper_accuracy, 2);
  if (ts.paper_accuracy) acc.back() = FormatFixedC(fs.mean - *ts.paper_accuracy, 2);
  table.rows.push_back(acc);
  return table;
}

reports::Table GridTable(const TableSpec& ts, const Scores& scores) {
  reports::Table table{ts.id, ts.title, {""}, {}};
  for (const auto& c : ts.column_labels) {
    table.columns.insert(table.columns.end(), {c + " ours", c + " paper", c + " diff"});
  }
  for (size_t i = 0; i < ts.row_labels.size(); ++i) {
    std::vector<std::string> row = {ts.row_labels[i]};
    for (size_t j = 0; j < ts.column_labels.size(); ++j) {
      const std::string& m = ts.cell_methods[i][j];
      auto it = scores.stats.find({scores.first_condition, m});
      const bool have = m != "x" && it != scores.stats.end();
      row.push_back(have ? FormatFixedC(it->second.mean, 2) + " (" + FormatFixedC(it->second.std, 2) + ")" : "x");
      std::optional<double> paper = ts.paper.empty() ? std::nullopt : ts.paper[i][j];
      std::optional<double> paper_std = ts.paper_std.empty() ? std::nullopt : ts.paper_std[i][j];
      row.push_back(paper ? FormatFixedC(*paper, 2) + (paper_std ? " (" + FormatFixedC(*paper_std, 2) + ")" : "")
                          : "x");
      row.push_back(have && paper ? FormatFixedC(it->second.mean - *paper, 2) : "");
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

// Mean classify time (ms) of the class's ok rows of `key`; 0 without rows.
double ClassMeanMs(const Scores& scores, const GroupKey& key, const std::string& label) {
  auto g = scores.groups.find(key);
  if (g == scores.groups.end()) return 0.0;
  auto v = g->second.ms_by_class.find(label);
  return v == g->second.ms_by_class.end() ? 0.0 : MeanOrZero(v->second);
}

// Unit-free comparison (ours ms vs the paper's minutes otherwise do not compare): each row's class
// mean over the last row's (icp_2d_eq2 in the p03 files; the paper: ICP 2D is "about as fast" as 3D
// with field templates and ~34% faster with CAD templates).
reports::Table TimesTable(const TableSpec& ts, const Scores& scores) {
  const auto& classes = Classes();
  reports::Table table{ts.id, ts.title, {"method"}, {}};
  for (const auto& c : classes) table.columns.insert(table.columns.end(), {c + " ours (ms)", c + " paper (min)"});
  const std::string& ref = ts.methods.back();
  table.columns.insert(table.columns.end(), {"class mean ours (ms)", "class mean paper (min)", "/ " + ref + " ours",
                                             "/ " + ref + " paper", "/ " + ref + " diff"});
  std::vector<double> ours_means, paper_means;
  for (size_t i = 0; i < ts.methods.size(); ++i) {
    std::vector<std::string> row = {ts.methods[i]};
    double sum_ours = 0, sum_paper = 0;
    for (size_t j = 0; j < classes.size(); ++j) {
      const double ours = ClassMeanMs(scores, {scores.first_condition, ts.methods[i]}, classes[j]);
      const double paper = ts.paper.empty() ? 0.0 : ts.paper[i][j].value_or(0);
      sum_ours += ours;
      sum_paper += paper;
      row.push_back(FormatFixedC(ours, 1));
      row.push_back(ts.paper.empty() ? "" : FormatFixedC(paper, 1));
    }
    row.push_back(FormatFixedC(sum_ours / classes.size(), 1));
    row.push_back(ts.paper.empty() ? "" : FormatFixedC(sum_paper / classes.size(), 2));
    ours_means.push_back(sum_ours / classes.size());
    paper_means.push_back(sum_paper / classes.size());
    table.rows.push_back(std::move(row));
  }
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const bool have = ours_means.back() > 0;
    const bool paper = !ts.paper.empty() && paper_means.back() > 0;
    const double ours = have ? ours_means[i] / ours_means.back() : 0.0;
    table.rows[i].push_back(have ? FormatFixedC(ours, 2) : "");
    table.rows[i].push_back(paper ? FormatFixedC(paper_means[i] / paper_means.back(), 2) : "");
    table.rows[i].push_back(have && paper ? FormatFixedC(ours - paper_means[i] / paper_means.back(), 2) : "");
  }
  return table;
}

// One line of the time-ratio table; returns our ratio (CAD / field, 0 without field time).
double AddRatioRow(const std::string& method, const std::string& what, double field_ms, double cad_ms,
                   std::optional<double> paper_field, std::optional<double> paper_cad, reports::Table* table) {
  const double ours = field_ms > 0 ? cad_ms / field_ms : 0.0;
  std::vector<std::string> row = {method, what, FormatFixedC(field_ms, 1), FormatFixedC(cad_ms, 1),
                                  FormatFixedC(ours, 3)};
  const bool paper = paper_field && paper_cad && *paper_field > 0;
  row.push_back(paper_field ? FormatFixedC(*paper_field, 2) : "");
  row.push_back(paper_cad ? FormatFixedC(*paper_cad, 2) : "");
  row.push_back(paper ? FormatFixedC(*paper_cad / *paper_field, 3) : "");
  row.push_back(paper && field_ms > 0 ? FormatFixedC(ours - *paper_cad / *paper_field, 3) : "");
  table->rows.push_back(std::move(row));
  return ours;
}

// Templates per test segment of the CAD condition: those trained on, or the recipe's count when this
// process did not train (merged shards).
double CadTemplates(const TableSpec& ts, const P03ReportInput& in) {
  double cad_templates = 0;
  auto it = in.template_counts.find(ts.cad_condition);
  if (it != in.template_counts.end()) {
    for (const auto& [label, n] : it->second) cad_templates += n;
  }
  if (cad_templates == 0) {
    for (const auto& [label, r] : in.params->cad.recipes) {
      cad_templates += static_cast<double>(d::KeptYaws(r, 0, in.params->cad.yaw_count).size()) * r.models;
    }
  }
  return cad_templates;
}

// Table V vs Table XII: per class, time with CAD templates / time with field templates. The ratio is
// unit-free, so ours (ms, C++, one machine, one run) and the paper's (minutes, Python, two different
// CPUs) compare directly; both conditions come from this run.
reports::Table TimeRatioTable(const TableSpec& ts, const Scores& scores, const P03ReportInput& in,
                              kit::MetricSink* sink) {
  const auto& classes = Classes();
  const double nc = static_cast<double>(classes.size());
  reports::Table table{ts.id, ts.title, {"method", "class", "field ours (ms)", "CAD ours (ms)",
                                         "ratio ours (CAD / field)", "Table V paper (min)", "Table XII paper (min)",
                                         "ratio paper", "ratio diff"}, {}};
  for (size_t i = 0; i < ts.methods.size(); ++i) {
    const GroupKey f{ts.field_condition, ts.methods[i]}, c{ts.cad_condition, ts.methods[i]};
    double field_sum = 0, cad_sum = 0, paper_field_sum = 0, paper_cad_sum = 0;
    for (size_t j = 0; j < classes.size(); ++j) {
      const double field_ms = ClassMeanMs(scores, f, classes[j]), cad_ms = ClassMeanMs(scores, c, classes[j]);
      std::optional<double> pf = ts.paper.empty() ? std::nullopt : ts.paper[i][j];
      std::optional<double> pc = ts.paper_cad.empty() ? std::nullopt : ts.paper_cad[i][j];
      field_sum += field_ms;
      cad_sum += cad_ms;
      paper_field_sum += pf.value_or(0);
      paper_cad_sum += pc.value_or(0);
      AddRatioRow(ts.methods[i], classes[j], field_ms, cad_ms, pf, pc, &table);
    }
    // The paper's "77% less time" is this row: 1 - (class mean of Table XII) / (class mean of Table V).
    const double ours = AddRatioRow(
        ts.methods[i], "class mean", field_sum / nc, cad_sum / nc,
        ts.paper.empty() ? std::nullopt : std::optional<double>(paper_field_sum / nc),
        ts.paper_cad.empty() ? std::nullopt : std::optional<double>(paper_cad_sum / nc), &table);
    if (scores.groups.count(f) && scores.groups.count(c)) {
      sink->Add("time_ratio/" + ts.methods[i], ours, reports::Direction::kLowerIsBetter);
    }
  }
  // Templates per test segment: field = the other folds' segments (mean over folds), CAD = the set.
  AddRatioRow("(templates per segment)", "count, not ms", MeanTrainingSize(*in.folds, in.params->folds),
              CadTemplates(ts, in), ts.paper_field_templates, ts.paper_cad_templates, &table);
  return table;
}

reports::Table TemplateCountsTable(const TableSpec& ts, const P03ReportInput& in) {
  reports::Table table{ts.id, ts.title, {"class", "models", "views kept per model", "templates ours",
                                         "templates paper", "diff"}, {}};
  std::string cad_name;
  for (const auto& c : in.params->conditions) {
    if (c.cad) {
      cad_name = c.name;
      break;
    }
  }
  std::map<std::string, int> counts;
  auto it = in.template_counts.find(cad_name);
  if (it != in.template_counts.end()) counts = it->second;
  int total = 0, total_paper = 0;
  for (const auto& c : Classes()) {
    auto r = in.params->cad.recipes.find(c);
    if (r == in.params->cad.recipes.end()) continue;
    // Counts from the templates actually trained on; the recipe when this process did not train.
    const int ours = counts.count(c) ? counts[c]
                                     : static_cast<int>(d::KeptYaws(r->second, 0, in.params->cad.yaw_count).size()) *
                                           r->second.models;
    const int paper = ts.paper_counts.count(c) ? static_cast<int>(ts.paper_counts.at(c)) : 0;
    total += ours;
    total_paper += paper;
    table.rows.push_back({c, std::to_string(r->second.models), std::to_string(r->second.views), std::to_string(ours),
                          std::to_string(paper), std::to_string(ours - paper)});
  }
  table.rows.push_back(
      {"total", "", "", std::to_string(total), std::to_string(total_paper), std::to_string(total - total_paper)});
  return table;
}

reports::Table ClassCountsTable(const TableSpec& ts, const P03ReportInput& in) {
  const int folds = in.params->folds;
  reports::Table table{ts.id, ts.title, {"class"}, {}};
  for (int f = 0; f < folds; ++f) table.columns.push_back("fold " + std::to_string(f));
  table.columns.insert(table.columns.end(), {"total ours", "paper", "diff"});
  int total = 0, total_paper = 0;
  for (const auto& c : Classes()) {
    std::vector<int> per_fold(folds, 0);
    for (size_t s = 0; s < in.segment_labels->size(); ++s) {
      if ((*in.segment_labels)[s] == c) ++per_fold[(*in.folds)[s]];
    }
    std::vector<std::string> row = {c};
    int n = 0;
    for (int v : per_fold) {
      row.push_back(std::to_string(v));
      n += v;
    }
    const int paper = ts.paper_counts.count(c) ? static_cast<int>(ts.paper_counts.at(c)) : 0;
    row.insert(row.end(), {std::to_string(n), std::to_string(paper), std::to_string(n - paper)});
    total += n;
    total_paper += paper;
    table.rows.push_back(std::move(row));
  }
  std::vector<std::string> row(table.columns.size(), "");
  row[0] = "total";
  row[row.size() - 3] = std::to_string(total);
  row[row.size() - 2] = std::to_string(total_paper);
  row[row.size() - 1] = std::to_string(total - total_paper);
  table.rows.push_back(std::move(row));
  return table;
}

}  // namespace

double MeanOrZero(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

std::optional<reports::Table> PaperTable(const TableSpec& ts, const Scores& scores, const P03ReportInput& in,
                                         kit::MetricSink* sink) {
  if (ts.kind == "confusion") return ConfusionTable(ts, scores);
  if (ts.kind == "accuracy_grid") return GridTable(ts, scores);
  if (ts.kind == "times") return TimesTable(ts, scores);
  if (ts.kind == "time_ratio") return TimeRatioTable(ts, scores, in, sink);
  if (ts.kind == "template_counts") return TemplateCountsTable(ts, in);
  return ClassCountsTable(ts, in);
}

}  // namespace perceptbench::experiments::p03
