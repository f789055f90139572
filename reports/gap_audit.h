// The large-gap rule of the gap audit (issue 19): where a published number and ours differ by more than
// our measurement can explain, the report says why (Comparison::why_kind / why, from the experiment
// file's `why:`), or marks the row "unexplained gap".
#pragma once

#include <optional>

#include "reports/result_model.h"

namespace perceptbench::reports {

/// Without an interval, a difference in percent over this many points is a large gap (issue 19: "or 10
/// points where there is none"); unit "fraction" (a proportion in [0, 1]) uses the same rule at 0.10.
inline constexpr double kLargeGapPoints = 10.0;
/// Without an interval and in any other unit (times, counts, lengths), a difference over this fraction
/// of |published| is a large gap. Not derived from data: the rule of the audit's brief, a difference a
/// reader calls another result rather than rounding or reading a number off a plot.
inline constexpr double kLargeGapRelative = 0.25;

/// The difference |ours - published| must exceed for a large gap; nullopt when either number is missing.
///   with our 95 % interval [ours_low, ours_high]: twice its half-width, i.e. ours_high - ours_low;
///   otherwise unit "%": kLargeGapPoints; unit "fraction": kLargeGapPoints / 100;
///   any other unit: kLargeGapRelative x |published| (published 0: any difference).
std::optional<double> LargeGapThreshold(const Comparison& c);

/// |ours - published| > LargeGapThreshold(c); false when either number is missing.
bool IsLargeGap(const Comparison& c);

/// A large gap the experiment file gives no why for.
bool IsUnexplainedGap(const Comparison& c);

/// Whether the report's comparisons are assessed at all: not in a quick run, whose numbers are not
/// comparable with the paper's.
bool GapsAssessed(const ExperimentReport& report);

/// The unexplained gaps of `report` (0 when GapsAssessed is false).
int CountUnexplainedGaps(const ExperimentReport& report);

}  // namespace perceptbench::reports
