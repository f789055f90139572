// Confidence intervals for binomial proportions and their differences: what decides a claim such as
// "CVFH recognises more objects than VFH" on a finite sample.
#pragma once

namespace perceptbench::evaluators {

/// 1.96: the two-sided 95 % quantile of the standard normal distribution.
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double low = 0.0, high = 0.0;
};

/// Wilson score interval of a proportion successes / n (E. B. Wilson, "Probable inference, the law of
/// succession, and statistical inference", JASA 22, 1927). 0 <= successes <= n; n = 0 gives [0, 1].
Interval WilsonInterval(int successes, int n, double z = kZ95);

/// Interval of the difference p_a - p_b of two independent proportions by Newcombe's hybrid score
/// method (R. G. Newcombe, "Interval estimation for the difference between independent proportions",
/// Stat. Med. 17, 1998, method 10): from the two Wilson intervals (l_a, u_a), (l_b, u_b),
///   low  = d - sqrt((p_a - l_a)^2 + (u_b - p_b)^2),  high = d + sqrt((u_a - p_a)^2 + (p_b - l_b)^2).
/// An empty sample (n = 0) gives [-1, 1].
Interval NewcombeDifferenceInterval(int successes_a, int n_a, int successes_b, int n_b, double z = kZ95);

/// Normal-approximation interval of the difference of two means, mean_a - mean_b +- z * sqrt(sd_a^2/n_a +
/// sd_b^2/n_b) (Welch's standard error; a large-sample interval). n_a, n_b >= 1.
Interval MeanDifferenceInterval(double mean_a, double sd_a, int n_a, double mean_b, double sd_b, int n_b,
                                double z = kZ95);

}  // namespace perceptbench::evaluators
