#include "reports/result_model.h"

namespace perceptbench::reports {

const char* ToString(RowStatus s) {
  switch (s) {
    case RowStatus::kOk:
      return "ok";
    case RowStatus::kFailed:
      return "failed";
    case RowStatus::kSkipped:
      return "skipped";
  }
  return "unknown";
}

std::optional<RowStatus> ParseRowStatus(const std::string& s) {
  if (s == "ok") return RowStatus::kOk;
  if (s == "failed") return RowStatus::kFailed;
  if (s == "skipped") return RowStatus::kSkipped;
  return std::nullopt;
}

const char* ToString(Direction d) {
  switch (d) {
    case Direction::kHigherIsBetter:
      return "higher_is_better";
    case Direction::kLowerIsBetter:
      return "lower_is_better";
  }
  return "unknown";
}

std::optional<Direction> ParseDirection(const std::string& s) {
  if (s == "higher_is_better") return Direction::kHigherIsBetter;
  if (s == "lower_is_better") return Direction::kLowerIsBetter;
  return std::nullopt;
}

const char* ToString(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::kConfirmed:
      return "confirmed";
    case ClaimVerdict::kRefuted:
      return "refuted";
    case ClaimVerdict::kInconclusive:
      return "inconclusive";
  }
  return "unknown";
}

std::optional<ClaimVerdict> ParseClaimVerdict(const std::string& s) {
  for (ClaimVerdict v : {ClaimVerdict::kConfirmed, ClaimVerdict::kRefuted, ClaimVerdict::kInconclusive}) {
    if (s == ToString(v)) return v;
  }
  return std::nullopt;
}

RowCounts CountRows(const ExperimentReport& report) {
  if (report.rows.empty() && report.summary_row_counts) return *report.summary_row_counts;
  RowCounts c;
  for (const ResultRow& r : report.rows) {
    ++c.total;
    c.ok += r.status == RowStatus::kOk;
    c.failed += r.status == RowStatus::kFailed;
    c.skipped += r.status == RowStatus::kSkipped;
  }
  return c;
}

}  // namespace perceptbench::reports
