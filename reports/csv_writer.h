// results.csv and tables/<id>.csv: writers and the readers merge and compare use.
//
// results.csv layout (one row per sample and method, rows in the order given, i.e. the runner's plan
// order):  trial_id,method,status,message,<label keys>,<value keys>,time_ms.<timing keys>
// Each group of keys is the sorted union over all rows; a row without a key has an empty cell. Values use
// FormatNumber (10 significant digits, C locale), timings FormatFixed(.., 3) in milliseconds. Label and
// value columns are told apart on reading by ResultsCsvColumns (recorded in summary.json); without it the
// reader infers (a column whose every cell is a number is a value column).
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/result_model.h"

namespace perceptbench::reports {

/// Which results.csv columns are labels, values and timings (keys without the "time_ms." prefix).
struct ResultsCsvColumns {
  std::vector<std::string> labels;
  std::vector<std::string> values;
  std::vector<std::string> timings;
};

inline constexpr const char* kTimingColumnPrefix = "time_ms.";

/// Checks what the CSV layout needs: non-empty keys, no label/value key equal to a fixed column
/// (trial_id, method, status, message) or starting with "time_ms.", no key both a label and a value,
/// unique (trial_id, method) pairs, no empty trial_id or method. The message names the row and key.
Status ValidateRows(const std::vector<ResultRow>& rows);
/// Sorted unions of the rows' keys.
ResultsCsvColumns ColumnsOf(const std::vector<ResultRow>& rows);

/// The exact text of results.csv (LF line ends). Fails when ValidateRows does. With
/// include_timings = false the time_ms.* columns are left out: the text that must be byte-identical
/// across thread counts and shardings (reliability.md G9).
Result<std::string> FormatResultsCsv(const std::vector<ResultRow>& rows, bool include_timings = true);
/// Parses results.csv text; `source` names it in errors ("<source>:<line>: ..."). With `columns`
/// (from summary.json), a header that does not match them exactly is an error.
Result<std::vector<ResultRow>> ParseResultsCsv(const std::string& text, const std::string& source,
                                               const ResultsCsvColumns* columns = nullptr);
Result<std::vector<ResultRow>> ReadResultsCsv(const std::string& path,
                                              const ResultsCsvColumns* columns = nullptr);

/// The text of tables/<id>.csv: header = columns, then rows. Fails when a row's width differs from the
/// header's or the id is not a safe file stem ([A-Za-z0-9_.-], not starting with '.').
Result<std::string> FormatTableCsv(const Table& table);
/// Parses a table CSV (first line = columns); id and title are left to the caller.
Result<Table> ParseTableCsv(const std::string& text, const std::string& source);

/// True when `s` is usable as a file stem for tables/<s>.csv.
bool IsSafeFileStem(const std::string& s);

}  // namespace perceptbench::reports
