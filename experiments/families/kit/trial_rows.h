// The rows of one trial: one per method, each carrying the trial id and the trial's common labels
// (category, model, scene, ...), so a family writes no base-row or failed-rows code of its own.
//
//   TrialRows rows(trial_id, {{"category", category}, {"model", model_id}});
//   if (!data.ok()) return rows.FailAll(method_labels, data.status());
//   reports::ResultRow row = rows.Start(label);
//   ...
//   rows.Add(std::move(row));
//   return rows.Take();
#pragma once

#include <map>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// Marks `row` failed with `status`'s message, prefixed with `context` when given ("ground truth: ...").
void MarkFailed(reports::ResultRow* row, const Status& status, const std::string& context = "");
/// Marks `row` skipped (an input the trial needs is absent, e.g. an object hidden in its view).
void MarkSkipped(reports::ResultRow* row, const std::string& reason);

class TrialRows {
 public:
  TrialRows(std::string trial_id, std::map<std::string, std::string> common_labels);

  /// A new ok row of `method` with the trial id and the common labels; not yet added.
  reports::ResultRow Start(const std::string& method) const;
  void Add(reports::ResultRow row) { rows_.push_back(std::move(row)); }
  /// One failed row per method with `status`'s message; returns every row of the trial.
  std::vector<reports::ResultRow> FailAll(const std::vector<std::string>& methods, const Status& status);
  /// Every row added, in order.
  std::vector<reports::ResultRow> Take() { return std::move(rows_); }

 private:
  std::string trial_id_;
  std::map<std::string, std::string> common_labels_;
  std::vector<reports::ResultRow> rows_;
};

}  // namespace perceptbench::experiments::kit
