// Rows grouped for aggregation: ok rows per (method, group) in plan order, failed counts per method,
// and the summary statistics every family's Aggregate computes over a field.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiments/families/kit/row_schema.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

using RowRefs = std::vector<const reports::ResultRow*>;

/// Sample statistics of one field over rows that have it.
struct FieldSummary {
  size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (n - 1 in the denominator); 0 for n = 1
};

/// Mean and sample standard deviation of `field` over the rows that hold it; nullopt when none does.
std::optional<FieldSummary> Summarize(const RowRefs& rows, const ValueField& field);
std::optional<FieldSummary> Summarize(const RowRefs& rows, const TimingField& field);
/// The sum of `field` over `rows` (a row without it counts 0).
double Sum(const RowRefs& rows, const ValueField& field);
/// The values of `field` over the rows that hold it, in row order.
std::vector<double> Collect(const RowRefs& rows, const TimingField& field);
/// The rows of `rows` whose `label` equals `value`.
RowRefs Where(const RowRefs& rows, const LabelField& label, const std::string& value);
/// The rows of `rows` whose `field` holds exactly `value`.
RowRefs Where(const RowRefs& rows, const ValueField& field, double value);

/// Ok rows by method and by the value of a group label ("" without one), in plan order.
class RowIndex {
 public:
  /// `group`: the label that splits a method's rows (e.g. a sweep value); nullptr = one group "".
  explicit RowIndex(const std::vector<reports::ResultRow>& rows, const LabelField* group = nullptr);
  /// Ok rows of `method` in `group` (empty when there are none).
  const RowRefs& Ok(const std::string& method, const std::string& group = "") const;
  /// Every ok row of `method`, all groups, in group order then plan order.
  RowRefs AllOk(const std::string& method) const;
  /// Groups of `method` that have ok rows, sorted.
  std::vector<std::string> Groups(const std::string& method) const;
  /// Failed rows of `method` (skipped rows are not counted).
  int Failed(const std::string& method) const;
  /// Failed rows of `method` in `group`, in plan order (empty when there are none): for metrics that
  /// count a failure as a wrong answer (a classifier's accuracy over every test sample).
  const RowRefs& FailedRows(const std::string& method, const std::string& group = "") const;

 private:
  std::map<std::string, std::map<std::string, RowRefs>> ok_;
  std::map<std::string, std::map<std::string, RowRefs>> failed_rows_;
  std::map<std::string, int> failed_;
};

}  // namespace perceptbench::experiments::kit
