#include "reports/result_model.h"

#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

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

namespace {

// provenance.run, or null when the report has none.
const nlohmann::json* RunProvenance(const ExperimentReport& report) {
  const nlohmann::json& p = *report.provenance;
  if (!p.is_object()) return nullptr;
  auto run = p.find("run");
  return run != p.end() && run->is_object() ? &*run : nullptr;
}

// Seconds since 1970 of "YYYY-MM-DDTHH:MM:SSZ" (what provenance records), or nullopt.
std::optional<double> ParseUtcSeconds(const nlohmann::json& value) {
  if (!value.is_string()) return std::nullopt;
  std::tm tm{};
  char zone = 0;
  if (std::sscanf(value.get<std::string>().c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &zone) != 7 || zone != 'Z') {
    return std::nullopt;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<double>(timegm(&tm));
}

}  // namespace

std::string RunSizeOf(const ExperimentReport& report) {
  const nlohmann::json* run = RunProvenance(report);
  if (!run) return "";
  if (auto size = run->find("size"); size != run->end() && size->is_string()) return size->get<std::string>();
  if (auto quick = run->find("quick"); quick != run->end() && quick->is_boolean()) {
    return quick->get<bool>() ? "quick" : "full";
  }
  return "";
}

std::optional<double> RunSecondsOf(const ExperimentReport& report) {
  const nlohmann::json* run = RunProvenance(report);
  if (!run || !run->contains("started_utc") || !run->contains("finished_utc")) return std::nullopt;
  const auto start = ParseUtcSeconds(run->at("started_utc")), end = ParseUtcSeconds(run->at("finished_utc"));
  if (!start || !end || *end < *start) return std::nullopt;
  return *end - *start;
}

}  // namespace perceptbench::reports
