// Nightly history: one CSV row per (night, experiment, metric), appended by scripts/nightly.sh through
// `perceptbench` and charted by index.html. Layout (header included):
//   date,commit,experiment,metric,value
// `date` is whatever sortable text the caller uses (ISO 8601, e.g. "2026-03-01" or
// "2026-03-01T02:00:00Z"); the chart orders nights by it as text.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/result_model.h"

namespace perceptbench::reports {

struct HistoryRow {
  std::string date;
  std::string commit;
  std::string experiment;
  std::string metric;
  double value = 0.0;
};

/// Every metric of every report as history rows for one night.
std::vector<HistoryRow> HistoryRowsFromReports(const std::vector<ExperimentReport>& reports,
                                               const std::string& date, const std::string& commit);
std::string FormatHistoryCsv(const std::vector<HistoryRow>& rows);
Result<std::vector<HistoryRow>> ParseHistoryCsv(const std::string& text, const std::string& source);
/// NotFound when the file is absent (a first night), so callers can treat that as empty.
Result<std::vector<HistoryRow>> ReadHistoryCsv(const std::string& path);
/// Reads `path` (absent = empty), appends `rows`, and rewrites it atomically.
Status AppendHistoryCsv(const std::string& path, const std::vector<HistoryRow>& rows);

}  // namespace perceptbench::reports
