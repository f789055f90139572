// summary.json -> ExperimentReport (ParseSummaryJson, ReadSummaryJson of json_writer.h): the reading
// half of the summary format, with every error naming the JSON path at fault.
#include <nlohmann/json.hpp>
#include <set>

#include "reports/file_io.h"
#include "reports/gap_audit.h"
#include "reports/json_writer.h"
#include "reports/text_format.h"

namespace perceptbench::reports {
namespace {

using nlohmann::json;
// ---- reading: every accessor names the JSON path at fault ----
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  Status Error(const std::string& path, const std::string& what) const {
    return InvalidInput(source_ + ": " + path + ": " + what);
  }
  Status Object(const json& j, const std::string& path) const {
    return j.is_object() ? Status::Ok() : Error(path, "expected an object");
  }
  Status Array(const json& j, const std::string& path) const {
    return j.is_array() ? Status::Ok() : Error(path, "expected an array");
  }
  // Only `allowed` keys may appear.
  Status Keys(const json& j, const std::string& path, std::initializer_list<const char*> allowed) const {
    PB_RETURN_IF_ERROR(Object(j, path));
    for (const auto& item : j.items()) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || item.key() == a;
      if (!ok) return Error(path + "." + item.key(), "unknown key");
    }
    return Status::Ok();
  }
  const json* Find(const json& j, const char* key) const {
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }
  Status String(const json& j, const std::string& path, const char* key, std::string* out,
                bool required = true) const {
    const json* v = Find(j, key);
    if (!v) return required ? Error(path + "." + key, "missing") : Status::Ok();
    if (!v->is_string()) return Error(path + "." + key, "expected a string");
    *out = v->get<std::string>();
    return Status::Ok();
  }
  Status Bool(const json& j, const std::string& path, const char* key, bool* out) const {
    const json* v = Find(j, key);
    if (!v) return Error(path + "." + key, "missing");
    if (!v->is_boolean()) return Error(path + "." + key, "expected true or false");
    *out = v->get<bool>();
    return Status::Ok();
  }
  Status Int(const json& j, const std::string& path, const char* key, int* out) const {
    const json* v = Find(j, key);
    if (!v) return Error(path + "." + key, "missing");
    if (!v->is_number_integer()) return Error(path + "." + key, "expected an integer");
    *out = v->get<int>();
    return Status::Ok();
  }
  Status Number(const json& v, const std::string& path, double* out) const {
    if (v.is_number()) {
      *out = v.get<double>();
      return Status::Ok();
    }
    if (v.is_string()) {
      const std::string s = v.get<std::string>();
      if (s == "nan" || s == "inf" || s == "-inf") {
        *out = *ParseNumber(s);
        return Status::Ok();
      }
    }
    return Error(path, "expected a number (or \"nan\", \"inf\", \"-inf\")");
  }
  Status Number(const json& j, const std::string& path, const char* key, double* out) const {
    const json* v = Find(j, key);
    if (!v) return Error(path + "." + key, "missing");
    return Number(*v, path + "." + key, out);
  }
  Status OptNumber(const json& j, const std::string& path, const char* key,
                   std::optional<double>* out) const {
    const json* v = Find(j, key);
    if (!v || v->is_null()) {
      out->reset();
      return Status::Ok();
    }
    double d = 0;
    PB_RETURN_IF_ERROR(Number(*v, path + "." + key, &d));
    *out = d;
    return Status::Ok();
  }
  Status Numbers(const json& j, const std::string& path, const char* key, std::vector<double>* out) const {
    const json* v = Find(j, key);
    if (!v) return Error(path + "." + key, "missing");
    PB_RETURN_IF_ERROR(Array(*v, path + "." + key));
    out->clear();
    for (size_t i = 0; i < v->size(); ++i) {
      double d = 0;
      PB_RETURN_IF_ERROR(Number((*v)[i], path + "." + key + "[" + std::to_string(i) + "]", &d));
      out->push_back(d);
    }
    return Status::Ok();
  }
  Status Strings(const json& j, const std::string& path, const char* key,
                 std::vector<std::string>* out) const {
    const json* v = Find(j, key);
    if (!v) return Error(path + "." + key, "missing");
    PB_RETURN_IF_ERROR(Array(*v, path + "." + key));
    out->clear();
    for (size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_string()) {
        return Error(path + "." + key + "[" + std::to_string(i) + "]", "expected a string");
      }
      out->push_back((*v)[i].get<std::string>());
    }
    return Status::Ok();
  }
  // Iterates an array member, calling fn(element, element_path).
  template <typename Fn>
  Status Each(const json& j, const std::string& path, const char* key, Fn fn) const {
    const json* v = Find(j, key);
    if (!v) return Error(path + "." + key, "missing");
    PB_RETURN_IF_ERROR(Array(*v, path + "." + key));
    for (size_t i = 0; i < v->size(); ++i) {
      PB_RETURN_IF_ERROR(fn((*v)[i], path + "." + key + "[" + std::to_string(i) + "]"));
    }
    return Status::Ok();
  }
  Status SeriesList(const json& j, const std::string& path, const char* key,
                    std::vector<LineSeries>* out) const {
    return Each(j, path, key, [&](const json& s, const std::string& p) -> Status {
      PB_RETURN_IF_ERROR(Keys(s, p, {"name", "x", "y"}));
      LineSeries ls;
      PB_RETURN_IF_ERROR(String(s, p, "name", &ls.name));
      PB_RETURN_IF_ERROR(Numbers(s, p, "x", &ls.x));
      PB_RETURN_IF_ERROR(Numbers(s, p, "y", &ls.y));
      out->push_back(std::move(ls));
      return Status::Ok();
    });
  }

 private:
  std::string source_;
};

}  // namespace

Result<ExperimentReport> ParseSummaryJson(const std::string& text, const std::string& source,
                                          ResultsCsvInfo* info) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    return InvalidInput(source + ": not valid JSON: " + e.what());
  }
  const Reader rd(source);
  PB_RETURN_IF_ERROR(rd.Keys(j, "$",
                             {"schema_version", "id", "title", "citation", "source", "task_family", "suite", "stand_in_note",
                              "metrics", "comparisons", "unexplained_gaps", "claims", "tables", "figures", "results_csv",
                              "provenance"}));
  int version = 0;
  PB_RETURN_IF_ERROR(rd.Int(j, "$", "schema_version", &version));
  if (version != kSummarySchemaVersion) {
    return rd.Error("$.schema_version", "unsupported version " + std::to_string(version) + " (expected " +
                                            std::to_string(kSummarySchemaVersion) + ")");
  }
  ExperimentReport r;
  PB_RETURN_IF_ERROR(rd.String(j, "$", "id", &r.id));
  PB_RETURN_IF_ERROR(rd.String(j, "$", "title", &r.title));
  PB_RETURN_IF_ERROR(rd.String(j, "$", "citation", &r.citation));
  PB_RETURN_IF_ERROR(rd.String(j, "$", "source", &r.source));
  PB_RETURN_IF_ERROR(rd.String(j, "$", "task_family", &r.task_family));
  PB_RETURN_IF_ERROR(rd.String(j, "$", "suite", &r.suite, /*required=*/false));  // absent before suites existed
  PB_RETURN_IF_ERROR(rd.String(j, "$", "stand_in_note", &r.stand_in_note));

  PB_RETURN_IF_ERROR(rd.Each(j, "$", "metrics", [&](const json& m, const std::string& p) -> Status {
    PB_RETURN_IF_ERROR(rd.Keys(m, p, {"name", "value", "direction", "tolerance", "is_timing", "repeats"}));
    Metric metric;
    std::string dir;
    PB_RETURN_IF_ERROR(rd.String(m, p, "name", &metric.name));
    PB_RETURN_IF_ERROR(rd.Number(m, p, "value", &metric.value));
    PB_RETURN_IF_ERROR(rd.String(m, p, "direction", &dir));
    const auto d = ParseDirection(dir);
    if (!d) return rd.Error(p + ".direction", "expected higher_is_better or lower_is_better, got '" + dir + "'");
    metric.direction = *d;
    PB_RETURN_IF_ERROR(rd.Number(m, p, "tolerance", &metric.tolerance));
    PB_RETURN_IF_ERROR(rd.Bool(m, p, "is_timing", &metric.is_timing));
    PB_RETURN_IF_ERROR(rd.Numbers(m, p, "repeats", &metric.repeats));
    r.metrics.push_back(std::move(metric));
    return Status::Ok();
  }));

  PB_RETURN_IF_ERROR(rd.Each(j, "$", "comparisons", [&](const json& c, const std::string& p) -> Status {
    PB_RETURN_IF_ERROR(rd.Keys(c, p, {"quantity", "published", "ours", "ours_low", "ours_high", "difference", "unit",
                                      "note", "metric", "why_kind", "why", "large_gap"}));
    Comparison cmp;
    PB_RETURN_IF_ERROR(rd.String(c, p, "quantity", &cmp.quantity));
    PB_RETURN_IF_ERROR(rd.OptNumber(c, p, "published", &cmp.published));
    PB_RETURN_IF_ERROR(rd.OptNumber(c, p, "ours", &cmp.ours));
    PB_RETURN_IF_ERROR(rd.String(c, p, "unit", &cmp.unit));
    PB_RETURN_IF_ERROR(rd.String(c, p, "note", &cmp.note));
    PB_RETURN_IF_ERROR(rd.String(c, p, "metric", &cmp.metric, /*required=*/false));
    PB_RETURN_IF_ERROR(rd.OptNumber(c, p, "ours_low", &cmp.ours_low));
    PB_RETURN_IF_ERROR(rd.OptNumber(c, p, "ours_high", &cmp.ours_high));
    PB_RETURN_IF_ERROR(rd.String(c, p, "why_kind", &cmp.why_kind, /*required=*/false));
    PB_RETURN_IF_ERROR(rd.String(c, p, "why", &cmp.why, /*required=*/false));
    r.comparisons.push_back(std::move(cmp));
    return Status::Ok();
  }));

  // Optional: summaries written before claims existed have none.
  if (j.contains("claims")) {
    PB_RETURN_IF_ERROR(rd.Each(j, "$", "claims", [&](const json& c, const std::string& p) -> Status {
      PB_RETURN_IF_ERROR(rd.Keys(
          c, p, {"id", "statement", "verdict", "evidence", "deciding_value", "interval_low", "interval_high", "unit"}));
      Claim claim;
      std::string verdict;
      PB_RETURN_IF_ERROR(rd.String(c, p, "id", &claim.id));
      PB_RETURN_IF_ERROR(rd.String(c, p, "statement", &claim.statement));
      PB_RETURN_IF_ERROR(rd.String(c, p, "verdict", &verdict));
      const auto v = ParseClaimVerdict(verdict);
      if (!v) return rd.Error(p + ".verdict", "expected confirmed, refuted or inconclusive, got '" + verdict + "'");
      claim.verdict = *v;
      PB_RETURN_IF_ERROR(rd.String(c, p, "evidence", &claim.evidence));
      PB_RETURN_IF_ERROR(rd.OptNumber(c, p, "deciding_value", &claim.deciding_value));
      PB_RETURN_IF_ERROR(rd.OptNumber(c, p, "interval_low", &claim.interval_low));
      PB_RETURN_IF_ERROR(rd.OptNumber(c, p, "interval_high", &claim.interval_high));
      PB_RETURN_IF_ERROR(rd.String(c, p, "unit", &claim.unit));
      r.claims.push_back(std::move(claim));
      return Status::Ok();
    }));
  }

  PB_RETURN_IF_ERROR(rd.Each(j, "$", "tables", [&](const json& t, const std::string& p) -> Status {
    PB_RETURN_IF_ERROR(rd.Keys(t, p, {"id", "title", "file", "columns", "rows"}));
    Table table;
    PB_RETURN_IF_ERROR(rd.String(t, p, "id", &table.id));
    PB_RETURN_IF_ERROR(rd.String(t, p, "title", &table.title));
    PB_RETURN_IF_ERROR(rd.Strings(t, p, "columns", &table.columns));
    PB_RETURN_IF_ERROR(rd.Each(t, p, "rows", [&](const json& row, const std::string& rp) -> Status {
      PB_RETURN_IF_ERROR(rd.Array(row, rp));
      std::vector<std::string> cells;
      for (size_t i = 0; i < row.size(); ++i) {
        if (!row[i].is_string()) return rd.Error(rp + "[" + std::to_string(i) + "]", "expected a string");
        cells.push_back(row[i].get<std::string>());
      }
      table.rows.push_back(std::move(cells));
      return Status::Ok();
    }));
    r.tables.push_back(std::move(table));
    return Status::Ok();
  }));

  const json* figures = rd.Find(j, "figures");
  if (!figures) return rd.Error("$.figures", "missing");
  PB_RETURN_IF_ERROR(rd.Keys(*figures, "$.figures", {"confusion_matrices", "line_charts", "bar_charts"}));
  PB_RETURN_IF_ERROR(rd.Each(*figures, "$.figures", "confusion_matrices",
                             [&](const json& f, const std::string& p) -> Status {
    PB_RETURN_IF_ERROR(rd.Keys(f, p, {"id", "title", "labels", "counts"}));
    ConfusionMatrixFigure fig;
    PB_RETURN_IF_ERROR(rd.String(f, p, "id", &fig.id));
    PB_RETURN_IF_ERROR(rd.String(f, p, "title", &fig.title));
    PB_RETURN_IF_ERROR(rd.Strings(f, p, "labels", &fig.labels));
    PB_RETURN_IF_ERROR(rd.Each(f, p, "counts", [&](const json& row, const std::string& rp) -> Status {
      PB_RETURN_IF_ERROR(rd.Array(row, rp));
      std::vector<double> v;
      for (size_t i = 0; i < row.size(); ++i) {
        double d = 0;
        PB_RETURN_IF_ERROR(rd.Number(row[i], rp + "[" + std::to_string(i) + "]", &d));
        v.push_back(d);
      }
      fig.counts.push_back(std::move(v));
      return Status::Ok();
    }));
    r.confusion_matrices.push_back(std::move(fig));
    return Status::Ok();
  }));
  PB_RETURN_IF_ERROR(rd.Each(*figures, "$.figures", "line_charts",
                             [&](const json& f, const std::string& p) -> Status {
    PB_RETURN_IF_ERROR(rd.Keys(f, p, {"id", "title", "x_label", "y_label", "series", "published"}));
    LineChartFigure fig;
    PB_RETURN_IF_ERROR(rd.String(f, p, "id", &fig.id));
    PB_RETURN_IF_ERROR(rd.String(f, p, "title", &fig.title));
    PB_RETURN_IF_ERROR(rd.String(f, p, "x_label", &fig.x_label));
    PB_RETURN_IF_ERROR(rd.String(f, p, "y_label", &fig.y_label));
    PB_RETURN_IF_ERROR(rd.SeriesList(f, p, "series", &fig.series));
    PB_RETURN_IF_ERROR(rd.SeriesList(f, p, "published", &fig.published));
    r.line_charts.push_back(std::move(fig));
    return Status::Ok();
  }));
  PB_RETURN_IF_ERROR(rd.Each(*figures, "$.figures", "bar_charts",
                             [&](const json& f, const std::string& p) -> Status {
    PB_RETURN_IF_ERROR(rd.Keys(f, p, {"id", "title", "value_label", "labels", "values", "upper"}));
    BarChartFigure fig;
    PB_RETURN_IF_ERROR(rd.String(f, p, "id", &fig.id));
    PB_RETURN_IF_ERROR(rd.String(f, p, "title", &fig.title));
    PB_RETURN_IF_ERROR(rd.String(f, p, "value_label", &fig.value_label));
    PB_RETURN_IF_ERROR(rd.Strings(f, p, "labels", &fig.labels));
    PB_RETURN_IF_ERROR(rd.Numbers(f, p, "values", &fig.values));
    PB_RETURN_IF_ERROR(rd.Numbers(f, p, "upper", &fig.upper));
    r.bar_charts.push_back(std::move(fig));
    return Status::Ok();
  }));

  const json* csv = rd.Find(j, "results_csv");
  if (!csv) return rd.Error("$.results_csv", "missing");
  PB_RETURN_IF_ERROR(rd.Keys(*csv, "$.results_csv",
                             {"file", "sha256", "rows", "ok", "failed", "skipped", "label_columns",
                              "value_columns", "timing_columns"}));
  ResultsCsvInfo csv_info;
  PB_RETURN_IF_ERROR(rd.String(*csv, "$.results_csv", "sha256", &csv_info.sha256));
  PB_RETURN_IF_ERROR(rd.Int(*csv, "$.results_csv", "rows", &csv_info.rows));
  PB_RETURN_IF_ERROR(rd.Int(*csv, "$.results_csv", "ok", &csv_info.ok));
  PB_RETURN_IF_ERROR(rd.Int(*csv, "$.results_csv", "failed", &csv_info.failed));
  PB_RETURN_IF_ERROR(rd.Int(*csv, "$.results_csv", "skipped", &csv_info.skipped));
  PB_RETURN_IF_ERROR(rd.Strings(*csv, "$.results_csv", "label_columns", &csv_info.columns.labels));
  PB_RETURN_IF_ERROR(rd.Strings(*csv, "$.results_csv", "value_columns", &csv_info.columns.values));
  PB_RETURN_IF_ERROR(rd.Strings(*csv, "$.results_csv", "timing_columns", &csv_info.columns.timings));

  const json* prov = rd.Find(j, "provenance");
  if (!prov) return rd.Error("$.provenance", "missing");
  PB_RETURN_IF_ERROR(rd.Object(*prov, "$.provenance"));
  r.provenance = *prov;

  const Status valid = ValidateReportParts(r);
  if (!valid.ok()) return valid.WithContext(source);
  r.summary_row_counts = RowCounts{csv_info.rows, csv_info.ok, csv_info.failed, csv_info.skipped};
  if (info) *info = std::move(csv_info);
  return r;
}

Result<ExperimentReport> ReadSummaryJson(const std::string& path, ResultsCsvInfo* info) {
  PB_ASSIGN_OR_RETURN(std::string text, ReadText(path));
  return ParseSummaryJson(text, path, info);
}

}  // namespace perceptbench::reports
