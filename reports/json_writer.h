// summary.json: everything of an ExperimentReport except its rows (which live in results.csv), plus the
// SHA-256 and column layout of results.csv so a reader can check it was built from exactly that file
// (reliability.md G12). Keys are sorted, numbers canonical (FormatNumber's 10 significant digits),
// non-finite numbers are the strings "nan", "inf", "-inf". Schema (schema_version 1):
//   { "schema_version": 1, "id", "title", "citation", "source", "task_family", "suite" (optional), "stand_in_note",
//     "metrics": [{"name","value","direction","tolerance","is_timing","repeats":[..]}],
//     "comparisons": [{"quantity","published"|null,"ours"|null,"difference"|null,"unit","note","metric"}],
//     "tables": [{"id","title","file":"tables/<id>.csv","columns":[..],"rows":[[..]]}],
//     "figures": {"confusion_matrices":[{"id","title","labels","counts"}],
//                 "line_charts":[{"id","title","x_label","y_label","series":[{"name","x","y"}],"published":[..]}],
//                 "bar_charts":[{"id","title","value_label","labels","values","upper"}]},
//     "results_csv": {"file":"results.csv","sha256","rows","ok","failed","skipped",
//                     "label_columns","value_columns","timing_columns"},
//     "provenance": {...as given by the runner...} }
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "datasets/core/status.h"
#include "reports/csv_writer.h"
#include "reports/result_model.h"

namespace perceptbench::reports {

inline constexpr int kSummarySchemaVersion = 1;

/// What summary.json says about results.csv.
struct ResultsCsvInfo {
  std::string sha256;  // lower-case hex of the file's bytes
  int rows = 0, ok = 0, failed = 0, skipped = 0;
  ResultsCsvColumns columns;
};

/// Checks the non-row parts (metric names unique and non-empty, figure shapes, table widths and ids,
/// provenance is an object). The message names the metric/figure/table.
Status ValidateReportParts(const ExperimentReport& report);

/// The summary.json document for `report` whose results.csv has the given SHA-256.
Result<nlohmann::json> SummaryToJson(const ExperimentReport& report, const std::string& results_sha256);
/// Its exact text (2-space indent, sorted keys, final newline).
Result<std::string> FormatSummaryJson(const ExperimentReport& report, const std::string& results_sha256);

/// Parses summary.json text into a report without rows; fills `info` when given. Unknown top-level
/// keys are errors (a newer writer's file); messages name `source` and the key.
Result<ExperimentReport> ParseSummaryJson(const std::string& text, const std::string& source,
                                          ResultsCsvInfo* info = nullptr);
Result<ExperimentReport> ReadSummaryJson(const std::string& path, ResultsCsvInfo* info = nullptr);

}  // namespace perceptbench::reports
