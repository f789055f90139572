#include "experiments/families/kit/trial_rows.h"

namespace perceptbench::experiments::kit {

void MarkFailed(reports::ResultRow* row, const Status& status, const std::string& context) {
  row->status = reports::RowStatus::kFailed;
  row->message = context.empty() ? status.message() : context + ": " + status.message();
}

void MarkSkipped(reports::ResultRow* row, const std::string& reason) {
  row->status = reports::RowStatus::kSkipped;
  row->message = reason;
}

TrialRows::TrialRows(std::string trial_id, std::map<std::string, std::string> common_labels)
    : trial_id_(std::move(trial_id)), common_labels_(std::move(common_labels)) {}

reports::ResultRow TrialRows::Start(const std::string& method) const {
  reports::ResultRow row;
  row.trial_id = trial_id_;
  row.method = method;
  row.labels = common_labels_;
  return row;
}

std::vector<reports::ResultRow> TrialRows::FailAll(const std::vector<std::string>& methods, const Status& status) {
  for (const std::string& m : methods) {
    reports::ResultRow row = Start(m);
    MarkFailed(&row, status);
    Add(std::move(row));
  }
  return Take();
}

}  // namespace perceptbench::experiments::kit
