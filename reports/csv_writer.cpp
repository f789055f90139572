#include "reports/csv_writer.h"

#include <algorithm>
#include <map>
#include <set>

#include "reports/file_io.h"
#include "reports/text_format.h"

namespace perceptbench::reports {
namespace {

const char* const kFixedColumns[] = {"trial_id", "method", "status", "message"};
constexpr int kTimingDecimals = 3;  // milliseconds with microsecond resolution

bool IsFixedColumn(const std::string& k) {
  for (const char* f : kFixedColumns) {
    if (k == f) return true;
  }
  return false;
}

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::string RowName(const ResultRow& r, size_t i) {
  return "row " + std::to_string(i) + " (trial '" + r.trial_id + "', method '" + r.method + "')";
}

void AppendLine(std::string* out, const std::vector<std::string>& fields) {
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) *out += ',';
    *out += fields[i];
  }
  *out += '\n';
}

}  // namespace

bool IsSafeFileStem(const std::string& s) {
  if (s.empty() || s[0] == '.' || s.size() > 200) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

Status ValidateRows(const std::vector<ResultRow>& rows) {
  std::set<std::pair<std::string, std::string>> seen;
  std::set<std::string> label_keys, value_keys;
  for (size_t i = 0; i < rows.size(); ++i) {
    const ResultRow& r = rows[i];
    if (r.trial_id.empty()) return InvalidInput(RowName(r, i) + ": empty trial_id");
    if (r.method.empty()) return InvalidInput(RowName(r, i) + ": empty method");
    if (!seen.insert({r.trial_id, r.method}).second) {
      return InvalidInput(RowName(r, i) + ": duplicate (trial_id, method)");
    }
    auto check_key = [&](const std::string& k, const char* kind) -> Status {
      if (k.empty()) return InvalidInput(RowName(r, i) + ": empty " + kind + " key");
      if (IsFixedColumn(k)) {
        return InvalidInput(RowName(r, i) + ": " + kind + " key '" + k + "' is a fixed column name");
      }
      if (StartsWith(k, kTimingColumnPrefix)) {
        return InvalidInput(RowName(r, i) + ": " + kind + " key '" + k + "' uses the prefix " +
                            kTimingColumnPrefix);
      }
      return Status::Ok();
    };
    for (const auto& [k, v] : r.labels) {
      PB_RETURN_IF_ERROR(check_key(k, "label"));
      label_keys.insert(k);
    }
    for (const auto& [k, v] : r.values) {
      PB_RETURN_IF_ERROR(check_key(k, "value"));
      value_keys.insert(k);
    }
    for (const auto& [k, v] : r.timings_ms) {
      if (k.empty()) return InvalidInput(RowName(r, i) + ": empty timing key");
    }
  }
  for (const std::string& k : label_keys) {
    if (value_keys.count(k)) return InvalidInput("key '" + k + "' is used both as a label and a value");
  }
  return Status::Ok();
}

ResultsCsvColumns ColumnsOf(const std::vector<ResultRow>& rows) {
  std::set<std::string> labels, values, timings;
  for (const ResultRow& r : rows) {
    for (const auto& kv : r.labels) labels.insert(kv.first);
    for (const auto& kv : r.values) values.insert(kv.first);
    for (const auto& kv : r.timings_ms) timings.insert(kv.first);
  }
  return {{labels.begin(), labels.end()}, {values.begin(), values.end()}, {timings.begin(), timings.end()}};
}

Result<std::string> FormatResultsCsv(const std::vector<ResultRow>& rows, bool include_timings) {
  PB_RETURN_IF_ERROR(ValidateRows(rows));
  ResultsCsvColumns cols = ColumnsOf(rows);
  if (!include_timings) cols.timings.clear();
  std::string out;
  std::vector<std::string> fields(std::begin(kFixedColumns), std::end(kFixedColumns));
  for (const auto& k : cols.labels) fields.push_back(CsvField(k));
  for (const auto& k : cols.values) fields.push_back(CsvField(k));
  for (const auto& k : cols.timings) fields.push_back(CsvField(kTimingColumnPrefix + k));
  AppendLine(&out, fields);
  for (const ResultRow& r : rows) {
    fields.clear();
    fields.push_back(CsvField(r.trial_id));
    fields.push_back(CsvField(r.method));
    fields.push_back(ToString(r.status));
    fields.push_back(r.message.empty() ? std::string() : CsvField(r.message));
    for (const auto& k : cols.labels) {
      auto it = r.labels.find(k);
      fields.push_back(it == r.labels.end() ? std::string() : CsvField(it->second));
    }
    for (const auto& k : cols.values) {
      auto it = r.values.find(k);
      fields.push_back(it == r.values.end() ? std::string() : FormatNumber(it->second));
    }
    for (const auto& k : cols.timings) {
      auto it = r.timings_ms.find(k);
      fields.push_back(it == r.timings_ms.end() ? std::string()
                                                : FormatFixed(it->second, kTimingDecimals));
    }
    AppendLine(&out, fields);
  }
  return out;
}

Result<std::vector<ResultRow>> ParseResultsCsv(const std::string& text, const std::string& source,
                                               const ResultsCsvColumns* columns) {
  PB_ASSIGN_OR_RETURN(std::vector<CsvRow> csv, ParseCsv(text, source));
  if (csv.empty()) return InvalidInput(source + ": empty file (no header)");
  const CsvRow& header = csv[0];
  const size_t width = header.size();
  std::vector<std::string> names;
  for (size_t c = 0; c < width; ++c) {
    if (!header[c] || header[c]->empty()) {
      return InvalidInput(source + ":1: empty column name at column " + std::to_string(c + 1));
    }
    names.push_back(*header[c]);
  }
  for (size_t c = 0; c < 4; ++c) {
    if (c >= width || names[c] != kFixedColumns[c]) {
      return InvalidInput(source + ":1: column " + std::to_string(c + 1) + " must be '" +
                          kFixedColumns[c] + "'");
    }
  }
  {
    std::set<std::string> unique(names.begin(), names.end());
    if (unique.size() != names.size()) return InvalidInput(source + ":1: duplicate column name");
  }
  // Column kinds: 0 label, 1 value, 2 timing.
  std::vector<int> kind(width, 0);
  std::vector<std::string> key(width);
  std::set<std::string> known_labels, known_values;
  if (columns) {
    known_labels.insert(columns->labels.begin(), columns->labels.end());
    known_values.insert(columns->values.begin(), columns->values.end());
    const size_t expected = 4 + columns->labels.size() + columns->values.size() + columns->timings.size();
    if (expected != width) {
      return InvalidInput(source + ":1: header has " + std::to_string(width) +
                          " columns, summary.json lists " + std::to_string(expected));
    }
  }
  for (size_t c = 4; c < width; ++c) {
    const std::string& n = names[c];
    if (StartsWith(n, kTimingColumnPrefix)) {
      kind[c] = 2;
      key[c] = n.substr(std::string(kTimingColumnPrefix).size());
      if (columns && std::find(columns->timings.begin(), columns->timings.end(), key[c]) ==
                         columns->timings.end()) {
        return InvalidInput(source + ":1: column '" + n + "' is not in summary.json's timing columns");
      }
      continue;
    }
    key[c] = n;
    if (columns) {
      if (known_values.count(n)) {
        kind[c] = 1;
      } else if (known_labels.count(n)) {
        kind[c] = 0;
      } else {
        return InvalidInput(source + ":1: column '" + n + "' is not in summary.json's columns");
      }
    } else {
      // Infer: a value column holds only numbers (or absent cells).
      bool all_numbers = true;
      for (size_t r = 1; r < csv.size() && all_numbers; ++r) {
        if (c < csv[r].size() && csv[r][c] && !ParseNumber(*csv[r][c])) all_numbers = false;
      }
      kind[c] = all_numbers ? 1 : 0;
    }
  }
  std::vector<ResultRow> rows;
  rows.reserve(csv.size() - 1);
  for (size_t r = 1; r < csv.size(); ++r) {
    const CsvRow& cells = csv[r];
    // Lines are 1-based and the header is line 1; quoted newlines make this approximate, so the
    // message also gives the record number.
    const std::string where = source + ": record " + std::to_string(r);
    if (cells.size() != width) {
      return InvalidInput(where + ": has " + std::to_string(cells.size()) + " fields, header has " +
                          std::to_string(width));
    }
    ResultRow row;
    row.trial_id = cells[0].value_or("");
    row.method = cells[1].value_or("");
    const auto status = ParseRowStatus(cells[2].value_or(""));
    if (!status) return InvalidInput(where + ": bad status '" + cells[2].value_or("") + "'");
    row.status = *status;
    row.message = cells[3].value_or("");
    for (size_t c = 4; c < width; ++c) {
      if (!cells[c]) continue;
      if (kind[c] == 0) {
        row.labels[key[c]] = *cells[c];
        continue;
      }
      const auto v = ParseNumber(*cells[c]);
      if (!v) return InvalidInput(where + ": column '" + names[c] + "': not a number: '" + *cells[c] + "'");
      (kind[c] == 1 ? row.values : row.timings_ms)[key[c]] = *v;
    }
    rows.push_back(std::move(row));
  }
  const Status valid = ValidateRows(rows);
  if (!valid.ok()) return valid.WithContext(source);
  return rows;
}

Result<std::vector<ResultRow>> ReadResultsCsv(const std::string& path, const ResultsCsvColumns* columns) {
  PB_ASSIGN_OR_RETURN(std::string text, ReadText(path));
  return ParseResultsCsv(text, path, columns);
}

Result<std::string> FormatTableCsv(const Table& table) {
  if (!IsSafeFileStem(table.id)) {
    return InvalidInput("table id '" + table.id + "' is not a safe file stem ([A-Za-z0-9_.-])");
  }
  if (table.columns.empty()) return InvalidInput("table '" + table.id + "': no columns");
  std::string out;
  std::vector<std::string> fields;
  for (const auto& c : table.columns) fields.push_back(CsvField(c));
  AppendLine(&out, fields);
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (table.rows[r].size() != table.columns.size()) {
      return InvalidInput("table '" + table.id + "': row " + std::to_string(r) + " has " +
                          std::to_string(table.rows[r].size()) + " cells, expected " +
                          std::to_string(table.columns.size()));
    }
    fields.clear();
    for (const auto& cell : table.rows[r]) fields.push_back(CsvField(cell));
    AppendLine(&out, fields);
  }
  return out;
}

Result<Table> ParseTableCsv(const std::string& text, const std::string& source) {
  PB_ASSIGN_OR_RETURN(std::vector<CsvRow> csv, ParseCsv(text, source));
  if (csv.empty()) return InvalidInput(source + ": empty table (no header)");
  Table t;
  for (const auto& c : csv[0]) t.columns.push_back(c.value_or(""));
  for (size_t r = 1; r < csv.size(); ++r) {
    if (csv[r].size() != t.columns.size()) {
      return InvalidInput(source + ": record " + std::to_string(r) + " has " +
                          std::to_string(csv[r].size()) + " fields, header has " +
                          std::to_string(t.columns.size()));
    }
    std::vector<std::string> row;
    for (const auto& c : csv[r]) row.push_back(c.value_or(""));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace perceptbench::reports
