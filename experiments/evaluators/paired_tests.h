// Paired significance tests for two methods run on the same trials (a head-to-head comparison):
// McNemar's exact test on per-trial correctness, the Wilcoxon signed-rank test on per-trial errors,
// and Holm's step-down correction when several pairs are tested at once. Distributions come from
// Boost.Math (binomial, normal); the exact signed-rank distribution is counted here.
#pragma once

#include <vector>

namespace perceptbench::evaluators {

/// McNemar's test, exact (binomial) form: of the n = b + c discordant trials (b: only method A is
/// correct, c: only method B is), how unlikely is a split at least this uneven when each is equally
/// likely (Q. McNemar, Psychometrika 12, 1947; exact form e.g. Agresti, "Categorical Data Analysis",
/// 3rd ed., Sec. 11.1.4). Two-sided p = min(1, 2 * P(X <= min(b, c))), X ~ Binomial(b + c, 1/2);
/// p = 1 when b + c = 0. b, c >= 0.
double McNemarExactP(int b, int c);

/// The Wilcoxon signed-rank test of paired differences d_i = a_i - b_i (F. Wilcoxon, Biometrics
/// Bulletin 1, 1945), two-sided, zero differences dropped (Wilcoxon's convention, SciPy's
/// zero_method="wilcox"), tied |d| given their mean rank.
struct SignedRankResult {
  int n = 0;               // non-zero differences
  double w_plus = 0.0;     // sum of the ranks of positive differences (a > b)
  double w_minus = 0.0;    // sum of the ranks of negative differences
  double p = 1.0;          // two-sided
  bool exact = false;      // exact null distribution (else the normal approximation)
  double z = 0.0;          // the normal approximation's statistic (0 when exact)
};

/// Up to this many non-zero differences without ties the p-value is exact (the null distribution of
/// W+ counted over all 2^n sign patterns); SciPy's "auto" method uses the same rule with 50, where
/// the normal approximation is already within about 1e-3 of the exact p. Above it, or with tied
/// |d|, the normal approximation with the tie correction of the variance,
///   var = n (n + 1) (2n + 1) / 24 - sum over tie groups (t^3 - t) / 48,
/// and a continuity correction: z = (|W+ - n (n + 1) / 4| - 1/2) / sqrt(var), p = 2 (1 - Phi(z)).
inline constexpr int kSignedRankExactMaxN = 50;

/// The signed-rank test of `differences` (non-finite entries are a programmer error). All zero or
/// empty: n = 0, p = 1.
SignedRankResult WilcoxonSignedRank(const std::vector<double>& differences);

/// Holm's step-down adjustment of m p-values for the family-wise error rate (S. Holm, "A simple
/// sequentially rejective multiple test procedure", Scand. J. Stat. 6, 1979): sorted ascending,
/// p'_(i) = max over j <= i of min(1, (m - j + 1) p_(j)); returned in the input's order.
std::vector<double> HolmAdjust(const std::vector<double>& p);

}  // namespace perceptbench::evaluators
