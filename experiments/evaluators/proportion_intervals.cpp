#include "experiments/evaluators/proportion_intervals.h"

#include <algorithm>
#include <cmath>

namespace perceptbench::evaluators {

Interval WilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval NewcombeDifferenceInterval(int successes_a, int n_a, int successes_b, int n_b, double z) {
  if (n_a <= 0 || n_b <= 0) return {-1.0, 1.0};
  const double pa = static_cast<double>(successes_a) / n_a, pb = static_cast<double>(successes_b) / n_b;
  const Interval a = WilsonInterval(successes_a, n_a, z), b = WilsonInterval(successes_b, n_b, z);
  const double d = pa - pb;
  return {d - std::hypot(pa - a.low, b.high - pb), d + std::hypot(a.high - pa, pb - b.low)};
}

Interval MeanDifferenceInterval(double mean_a, double sd_a, int n_a, double mean_b, double sd_b, int n_b, double z) {
  const double d = mean_a - mean_b;
  const double se = std::sqrt(sd_a * sd_a / std::max(1, n_a) + sd_b * sd_b / std::max(1, n_b));
  return {d - z * se, d + z * se};
}

}  // namespace perceptbench::evaluators
