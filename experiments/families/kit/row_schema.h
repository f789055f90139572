// Typed result rows: a family declares its row fields once (name, kind, unit, description) and
// writes and reads them through the returned field handles, never through string keys with
// defaults. The schema also checks that a row holds only declared fields, so a typo in a key is a
// failed check in the family's tests, not a silently empty column.
//
//   RowSchema schema;
//   const ValueField nodes = schema.Value("nodes", "neurons", "network size after training");
//   const TimingField reconstruct = schema.Timing("reconstruct", "wall time of Reconstruct()");
//   nodes.Set(&row, 97);                          // row.values["nodes"] = 97
//   std::optional<double> n = nodes.Get(row);     // nullopt where the row has none
//
// Keyed families of fields ("eps_g@e010", "stage.grow") are declared once with a pattern and
// resolved per key: `schema.ValueFamily("trace@epoch", ...).At("eps_g@e010")`.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

enum class FieldKind { kLabel, kValue, kTiming };

/// One declared column of results.csv.
struct FieldSpec {
  std::string name;  // the key; for a keyed family, its pattern (documentation only)
  FieldKind kind = FieldKind::kValue;
  std::string unit;         // "mm", "neurons", "ms", "" for labels and plain counts
  std::string description;  // one line, shown by `perceptbench list families --fields`
  bool keyed = false;       // a family of keys matched by `prefix` (see RowSchema::ValueFamily)
  std::string prefix;       // keyed: every key starting with this prefix belongs to the family
};

/// A numeric column (ResultRow::values).
class ValueField {
 public:
  explicit ValueField(std::string key) : key_(std::move(key)) {}
  const std::string& key() const { return key_; }
  void Set(reports::ResultRow* row, double v) const { row->values[key_] = v; }
  std::optional<double> Get(const reports::ResultRow& row) const;

 private:
  std::string key_;
};

/// A categorical column (ResultRow::labels).
class LabelField {
 public:
  explicit LabelField(std::string key) : key_(std::move(key)) {}
  const std::string& key() const { return key_; }
  void Set(reports::ResultRow* row, std::string v) const { row->labels[key_] = std::move(v); }
  /// The label, or "" where the row has none.
  const std::string& Get(const reports::ResultRow& row) const;
  bool Has(const reports::ResultRow& row) const { return row.labels.count(key_) > 0; }

 private:
  std::string key_;
};

/// A wall-time column in milliseconds (ResultRow::timings_ms; excluded from determinism checks).
class TimingField {
 public:
  explicit TimingField(std::string key) : key_(std::move(key)) {}
  const std::string& key() const { return key_; }
  void Set(reports::ResultRow* row, double ms) const { row->timings_ms[key_] = ms; }
  std::optional<double> Get(const reports::ResultRow& row) const;

 private:
  std::string key_;
};

/// A declared family of keys sharing a prefix (per-epoch traces, per-stage timings).
template <class Field>
class KeyedField {
 public:
  explicit KeyedField(std::string prefix) : prefix_(std::move(prefix)) {}
  /// The field for one key; `key` must start with the family's prefix (checked).
  Field At(const std::string& key) const;
  const std::string& prefix() const { return prefix_; }

 private:
  std::string prefix_;
};

/// The row fields of one family. Declaring a name twice is a programmer error.
class RowSchema {
 public:
  LabelField Label(const std::string& name, const std::string& description);
  ValueField Value(const std::string& name, const std::string& unit, const std::string& description);
  TimingField Timing(const std::string& name, const std::string& description);
  /// Keys `prefix` + anything. `pattern` documents the rest ("eps_g@e<epoch, 3 digits>").
  KeyedField<ValueField> ValueFamily(const std::string& prefix, const std::string& pattern, const std::string& unit,
                                     const std::string& description);
  KeyedField<TimingField> TimingFamily(const std::string& prefix, const std::string& pattern,
                                       const std::string& description);

  const std::vector<FieldSpec>& fields() const { return fields_; }
  /// Ok when every label, value and timing of `row` is declared with its kind; else names the first
  /// undeclared key and the row.
  Status CheckRow(const reports::ResultRow& row) const;

 private:
  void Declare(FieldSpec spec);
  bool Declared(const std::string& key, FieldKind kind) const;
  std::vector<FieldSpec> fields_;
};

/// Every key of the keyed family `family` that `row` holds, without the family's prefix, with its value,
/// in key order ("stage.icp" -> {"icp", ms}).
std::vector<std::pair<std::string, double>> Entries(const reports::ResultRow& row,
                                                    const KeyedField<ValueField>& family);
std::vector<std::pair<std::string, double>> Entries(const reports::ResultRow& row,
                                                    const KeyedField<TimingField>& family);

template <class Field>
Field KeyedField<Field>::At(const std::string& key) const {
  PB_CHECK(key.compare(0, prefix_.size(), prefix_) == 0) << "key '" << key << "' is not in family '" << prefix_ << "'";
  return Field(key);
}

}  // namespace perceptbench::experiments::kit
