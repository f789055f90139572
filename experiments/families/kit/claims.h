// Claims with verdicts, one mechanism for every family: a paper's comparative claim ("A beats B",
// "X stays below c") is checked on our numbers and recorded as reports::Claim with the quantity that
// decides it and its 95 % interval. The rule is the same everywhere:
//   confirmed     the interval lies wholly on the claimed side,
//   refuted       it lies wholly on the other side,
//   inconclusive  it contains the boundary (our sample cannot tell).
#pragma once

#include <string>

#include "experiments/families/kit/row_index.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// One side of a comparison of proportions: `successes` of `n` (e.g. objects recognised).
struct Proportion {
  std::string name;  // "CVFH, N = 5"
  int successes = 0;
  int n = 0;
};

/// One side of a comparison of means.
struct Mean {
  std::string name;
  FieldSummary summary;
};

/// "a's proportion is higher than b's", decided by Newcombe's interval of p_a - p_b (in points, x100).
reports::Claim ClaimHigherProportion(const std::string& id, const std::string& statement, const Proportion& a,
                                     const Proportion& b);

/// "a's mean is higher (`higher` = true) or lower than b's", decided by the normal-approximation
/// interval of mean_a - mean_b (independent samples; Welch's standard error). `unit` of the means.
reports::Claim ClaimMeanDifference(const std::string& id, const std::string& statement, const Mean& a, const Mean& b,
                                   bool higher, const std::string& unit);

/// The verdict of "the quantity is above 0" (`above` = true) or below 0, given its interval.
reports::ClaimVerdict VerdictFromInterval(double low, double high, bool above);

}  // namespace perceptbench::experiments::kit
