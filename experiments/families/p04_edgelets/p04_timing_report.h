// Internals of the "p04_edgelet_timing" family's report (p04_timing_aggregate.cpp dispatches): the read-off of one
// search within a budget, shared by the budget figures (p04_timing_budget.cpp, Figs. 6, 8) and the per-object clips
// (p04_timing_clips.cpp, Figs. 9, 11), the first-detection figure (p04_timing_first_detection.cpp, Fig. 10), and the
// labels the report's keys use.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p04_edgelets/p04_timing.h"
#include "experiments/families/p04_edgelets/p04_timing_rows.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p04 {

inline std::string TimingNum(double v, int decimals = 3) {
  return std::isnan(v) ? "-" : reports::FormatFixedC(v, decimals);
}
inline std::string RateLabel(double f) { return reports::FormatGeneralC(f); }
inline std::string SizeLabel(int k) { return "objects=" + std::to_string(k); }
inline kit::RowRefs WhereSize(const kit::RowRefs& rows, int k) {
  return kit::Where(rows, TimingRows().library_objects, double(k));
}

/// What one search found within `budget_ms` (the line detector's time included): per truth box a correct detection,
/// the detections and false ones, the time of the first correct detection (ms since the frame began).
struct WithinBudget {
  std::vector<TruthRecord> truth;
  std::vector<bool> hit;
  int detections = 0, false_detections = 0;
  std::optional<double> first_correct_ms;
};

Result<WithinBudget> SearchWithin(const reports::ResultRow& r, double budget_ms);

/// Whether the search of `r` found its focus object within the budget, and when.
Result<std::pair<bool, std::optional<double>>> FocusFound(const reports::ResultRow& r, double budget_ms);

/// Fig. 10 (first_detection): its table, charts, metrics and ratio claims.
Status AggregateFirstDetection(const kit::RowRefs& ok, const P04TimingParams& p, reports::ExperimentReport* report);
/// Figs. 6 and 8 (budget), and with per-object clips Figs. 9 and 11 (AddGaps, AddClutter).
Status AggregateBudget(const kit::RowRefs& ok, const P04TimingParams& p, reports::ExperimentReport* report);
/// Fig. 9: per clip object the gaps (in frames) between consecutive frames with a correct detection of it, and the
/// share of gaps of at most gap_within_frames ("found within 3 processed-frames from a previous correct detection").
Status AddGaps(const kit::RowRefs& ok, const P04TimingParams& p, kit::MetricSink* sink,
               reports::ExperimentReport* report);
/// Fig. 11: per clip object and clutter-share bin (0.1 wide) the frames, the share with a correct detection of the
/// object within the budget and the mean time to it; the claim on the frames of [clutter_claim_low, high).
Status AddClutter(const kit::RowRefs& ok, const P04TimingParams& p, kit::MetricSink* sink,
                  reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p04
