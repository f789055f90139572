#include "reports/gap_audit.h"

#include <cmath>

namespace perceptbench::reports {

std::optional<double> LargeGapThreshold(const Comparison& c) {
  if (!c.published || !c.ours) return std::nullopt;
  if (c.ours_low && c.ours_high) return *c.ours_high - *c.ours_low;
  if (c.unit == "%") return kLargeGapPoints;
  if (c.unit == "fraction") return kLargeGapPoints / 100.0;
  return kLargeGapRelative * std::fabs(*c.published);
}

bool IsLargeGap(const Comparison& c) {
  const std::optional<double> threshold = LargeGapThreshold(c);
  return threshold && std::fabs(*c.ours - *c.published) > *threshold;
}

bool IsUnexplainedGap(const Comparison& c) { return c.why_kind.empty() && IsLargeGap(c); }

bool GapsAssessed(const ExperimentReport& report) { return RunSizeOf(report) != "quick"; }

int CountUnexplainedGaps(const ExperimentReport& report) {
  if (!GapsAssessed(report)) return 0;
  int n = 0;
  for (const Comparison& c : report.comparisons) n += IsUnexplainedGap(c) ? 1 : 0;
  return n;
}

}  // namespace perceptbench::reports
