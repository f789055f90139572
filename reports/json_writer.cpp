#include "reports/json_writer.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "reports/file_io.h"
#include "reports/gap_audit.h"
#include "reports/text_format.h"

namespace perceptbench::reports {
namespace {

using nlohmann::json;

json Num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return CanonicalNumber(v);
}
json OptNum(const std::optional<double>& v) { return v ? Num(*v) : json(nullptr); }
json Nums(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(Num(x));
  return a;
}
json Series(const std::vector<LineSeries>& series) {
  json a = json::array();
  for (const LineSeries& s : series) a.push_back({{"name", s.name}, {"x", Nums(s.x)}, {"y", Nums(s.y)}});
  return a;
}

}  // namespace

Status ValidateReportParts(const ExperimentReport& report) {
  if (report.id.empty()) return InvalidInput("report: empty id");
  std::set<std::string> names;
  for (const Metric& m : report.metrics) {
    if (m.name.empty()) return InvalidInput("report '" + report.id + "': metric with an empty name");
    if (!names.insert(m.name).second) {
      return InvalidInput("report '" + report.id + "': duplicate metric '" + m.name + "'");
    }
    if (!(m.tolerance >= 0)) {
      return InvalidInput("report '" + report.id + "': metric '" + m.name + "': negative tolerance");
    }
  }
  std::set<std::string> table_ids;
  for (const Table& t : report.tables) {
    if (!table_ids.insert(t.id).second) {
      return InvalidInput("report '" + report.id + "': duplicate table id '" + t.id + "'");
    }
    PB_RETURN_IF_ERROR(FormatTableCsv(t).status());
  }
  for (const ConfusionMatrixFigure& f : report.confusion_matrices) {
    const std::string where = "report '" + report.id + "': confusion matrix '" + f.id + "'";
    if (f.counts.size() != f.labels.size()) return InvalidInput(where + ": rows != labels");
    for (const auto& row : f.counts) {
      if (row.size() != f.labels.size()) return InvalidInput(where + ": a row's width != labels");
    }
    std::set<std::string> unique(f.labels.begin(), f.labels.end());
    if (unique.size() != f.labels.size()) return InvalidInput(where + ": duplicate class label");
  }
  for (const LineChartFigure& f : report.line_charts) {
    for (const auto* list : {&f.series, &f.published}) {
      for (const LineSeries& s : *list) {
        if (s.x.size() != s.y.size()) {
          return InvalidInput("report '" + report.id + "': line chart '" + f.id + "': series '" +
                              s.name + "' has x and y of different lengths");
        }
      }
    }
  }
  for (const BarChartFigure& f : report.bar_charts) {
    const std::string where = "report '" + report.id + "': bar chart '" + f.id + "'";
    if (f.values.size() != f.labels.size()) return InvalidInput(where + ": values != labels");
    if (!f.upper.empty() && f.upper.size() != f.values.size()) {
      return InvalidInput(where + ": upper must be empty or sized like values");
    }
  }
  if (!report.provenance->is_object()) {
    return InvalidInput("report '" + report.id + "': provenance must be a JSON object");
  }
  return Status::Ok();
}

Result<json> SummaryToJson(const ExperimentReport& report, const std::string& results_sha256) {
  PB_RETURN_IF_ERROR(ValidateReportParts(report));
  PB_RETURN_IF_ERROR(ValidateRows(report.rows));
  json j = json::object();
  j["schema_version"] = kSummarySchemaVersion;
  j["id"] = report.id;
  j["title"] = report.title;
  j["citation"] = report.citation;
  j["source"] = report.source;
  j["task_family"] = report.task_family;
  if (!report.suite.empty()) j["suite"] = report.suite;
  j["stand_in_note"] = report.stand_in_note;

  json metrics = json::array();
  for (const Metric& m : report.metrics) {
    metrics.push_back({{"name", m.name},
                       {"value", Num(m.value)},
                       {"direction", ToString(m.direction)},
                       {"tolerance", Num(m.tolerance)},
                       {"is_timing", m.is_timing},
                       {"repeats", Nums(m.repeats)}});
  }
  j["metrics"] = metrics;

  json comparisons = json::array();
  const bool assessed = GapsAssessed(report);  // large_gap is null in a quick run (reports/gap_audit.h)
  for (const Comparison& c : report.comparisons) {
    std::optional<double> diff;
    if (c.published && c.ours) diff = *c.ours - *c.published;
    comparisons.push_back({{"quantity", c.quantity}, {"published", OptNum(c.published)}, {"ours", OptNum(c.ours)},
                           {"ours_low", OptNum(c.ours_low)}, {"ours_high", OptNum(c.ours_high)},
                           {"difference", OptNum(diff)}, {"unit", c.unit}, {"note", c.note}, {"metric", c.metric},
                           {"why_kind", c.why_kind}, {"why", c.why},
                           {"large_gap", assessed ? json(IsLargeGap(c)) : json(nullptr)}});
  }
  j["comparisons"] = comparisons;
  j["unexplained_gaps"] = CountUnexplainedGaps(report);

  json claims = json::array();
  for (const Claim& c : report.claims) {
    claims.push_back({{"id", c.id},
                      {"statement", c.statement},
                      {"verdict", ToString(c.verdict)},
                      {"evidence", c.evidence},
                      {"deciding_value", OptNum(c.deciding_value)},
                      {"interval_low", OptNum(c.interval_low)},
                      {"interval_high", OptNum(c.interval_high)},
                      {"unit", c.unit}});
  }
  j["claims"] = claims;

  json tables = json::array();
  for (const Table& t : report.tables) {
    tables.push_back({{"id", t.id},
                      {"title", t.title},
                      {"file", "tables/" + t.id + ".csv"},
                      {"columns", t.columns},
                      {"rows", t.rows}});
  }
  j["tables"] = tables;

  json cms = json::array();
  for (const ConfusionMatrixFigure& f : report.confusion_matrices) {
    json counts = json::array();
    for (const auto& row : f.counts) counts.push_back(Nums(row));
    cms.push_back({{"id", f.id}, {"title", f.title}, {"labels", f.labels}, {"counts", counts}});
  }
  json lines = json::array();
  for (const LineChartFigure& f : report.line_charts) {
    lines.push_back({{"id", f.id},
                     {"title", f.title},
                     {"x_label", f.x_label},
                     {"y_label", f.y_label},
                     {"series", Series(f.series)},
                     {"published", Series(f.published)}});
  }
  json bars = json::array();
  for (const BarChartFigure& f : report.bar_charts) {
    bars.push_back({{"id", f.id},
                    {"title", f.title},
                    {"value_label", f.value_label},
                    {"labels", f.labels},
                    {"values", Nums(f.values)},
                    {"upper", Nums(f.upper)}});
  }
  j["figures"] = {{"confusion_matrices", cms}, {"line_charts", lines}, {"bar_charts", bars}};

  RowCounts counts;  // from the rows themselves, never from summary_row_counts
  for (const ResultRow& r : report.rows) {
    ++counts.total;
    counts.ok += r.status == RowStatus::kOk;
    counts.failed += r.status == RowStatus::kFailed;
    counts.skipped += r.status == RowStatus::kSkipped;
  }
  const ResultsCsvColumns cols = ColumnsOf(report.rows);
  j["results_csv"] = {{"file", "results.csv"},
                      {"sha256", results_sha256},
                      {"rows", counts.total},
                      {"ok", counts.ok},
                      {"failed", counts.failed},
                      {"skipped", counts.skipped},
                      {"label_columns", cols.labels},
                      {"value_columns", cols.values},
                      {"timing_columns", cols.timings}};
  j["provenance"] = *report.provenance;
  return j;
}

Result<std::string> FormatSummaryJson(const ExperimentReport& report, const std::string& results_sha256) {
  PB_ASSIGN_OR_RETURN(json j, SummaryToJson(report, results_sha256));
  // ensure_ascii=false keeps UTF-8 names readable; invalid UTF-8 is replaced, never thrown on.
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace perceptbench::reports
