#include "reports/history.h"

#include "reports/file_io.h"
#include "reports/text_format.h"

namespace perceptbench::reports {
namespace {
const char* const kHeader[] = {"date", "commit", "experiment", "metric", "value"};
}

std::vector<HistoryRow> HistoryRowsFromReports(const std::vector<ExperimentReport>& reports,
                                               const std::string& date, const std::string& commit) {
  std::vector<HistoryRow> rows;
  for (const ExperimentReport& r : reports) {
    for (const Metric& m : r.metrics) rows.push_back({date, commit, r.id, m.name, m.value});
  }
  return rows;
}

std::string FormatHistoryCsv(const std::vector<HistoryRow>& rows) {
  std::string out = "date,commit,experiment,metric,value\n";
  for (const HistoryRow& h : rows) {
    out += CsvField(h.date) + "," + CsvField(h.commit) + "," + CsvField(h.experiment) + "," +
           CsvField(h.metric) + "," + FormatNumber(h.value) + "\n";
  }
  return out;
}

Result<std::vector<HistoryRow>> ParseHistoryCsv(const std::string& text, const std::string& source) {
  PB_ASSIGN_OR_RETURN(std::vector<CsvRow> csv, ParseCsv(text, source));
  if (csv.empty()) return std::vector<HistoryRow>{};
  if (csv[0].size() != 5) return InvalidInput(source + ":1: expected header date,commit,experiment,metric,value");
  for (size_t c = 0; c < 5; ++c) {
    if (csv[0][c].value_or("") != kHeader[c]) {
      return InvalidInput(source + ":1: column " + std::to_string(c + 1) + " must be '" + kHeader[c] + "'");
    }
  }
  std::vector<HistoryRow> rows;
  for (size_t r = 1; r < csv.size(); ++r) {
    const std::string where = source + ": record " + std::to_string(r);
    if (csv[r].size() != 5) return InvalidInput(where + ": expected 5 fields");
    HistoryRow h;
    h.date = csv[r][0].value_or("");
    h.commit = csv[r][1].value_or("");
    h.experiment = csv[r][2].value_or("");
    h.metric = csv[r][3].value_or("");
    const auto v = ParseNumber(csv[r][4].value_or(""));
    if (!v) return InvalidInput(where + ": value is not a number: '" + csv[r][4].value_or("") + "'");
    h.value = *v;
    rows.push_back(std::move(h));
  }
  return rows;
}

Result<std::vector<HistoryRow>> ReadHistoryCsv(const std::string& path) {
  PB_ASSIGN_OR_RETURN(std::string text, ReadText(path));
  return ParseHistoryCsv(text, path);
}

Status AppendHistoryCsv(const std::string& path, const std::vector<HistoryRow>& rows) {
  std::vector<HistoryRow> all;
  auto existing = ReadHistoryCsv(path);
  if (existing.ok()) {
    all = std::move(existing).value();
  } else if (existing.status().code() != StatusCode::kNotFound) {
    return existing.status();
  }
  all.insert(all.end(), rows.begin(), rows.end());
  return AtomicWriteText(path, FormatHistoryCsv(all));
}

}  // namespace perceptbench::reports
