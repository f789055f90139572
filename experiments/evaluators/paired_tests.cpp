#include "experiments/evaluators/paired_tests.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>

#include "datasets/core/check.h"

namespace perceptbench::evaluators {
namespace {

// P(W+ <= t) under the null hypothesis for n untied ranks 1..n: the number of subsets of {1..n} whose
// sum is <= t, over 2^n. counts[s] = number of subsets with sum s, built one rank at a time.
double ExactSignedRankCdf(int n, double t) {
  const int max_sum = n * (n + 1) / 2;
  std::vector<double> counts(static_cast<size_t>(max_sum) + 1, 0.0);
  counts[0] = 1.0;
  for (int rank = 1; rank <= n; ++rank) {
    for (int s = rank * (rank + 1) / 2; s >= rank; --s) counts[s] += counts[s - rank];
  }
  double below = 0.0;
  for (int s = 0; s <= max_sum && s <= t + 1e-9; ++s) below += counts[s];
  return below / std::ldexp(1.0, n);
}

}  // namespace

double McNemarExactP(int b, int c) {
  PB_CHECK(b >= 0 && c >= 0);
  const int n = b + c;
  if (n == 0) return 1.0;
  const boost::math::binomial_distribution<double> discordant(n, 0.5);
  return std::min(1.0, 2.0 * boost::math::cdf(discordant, std::min(b, c)));
}

SignedRankResult WilcoxonSignedRank(const std::vector<double>& differences) {
  std::vector<double> d;
  for (double v : differences) {
    PB_CHECK(std::isfinite(v));
    if (v != 0.0) d.push_back(v);
  }
  SignedRankResult r;
  r.n = static_cast<int>(d.size());
  if (r.n == 0) return r;
  std::vector<size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return std::fabs(d[a]) < std::fabs(d[b]); });
  // Mean ranks over groups of equal |d|; tie_term = sum of t^3 - t over the groups.
  double tie_term = 0.0;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && std::fabs(d[order[j + 1]]) == std::fabs(d[order[i]])) ++j;
    const double rank = 0.5 * static_cast<double>(i + j + 2);  // ranks i+1 .. j+1
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    for (size_t k = i; k <= j; ++k) (d[order[k]] > 0 ? r.w_plus : r.w_minus) += rank;
    i = j + 1;
  }
  const double n = r.n;
  const double t_stat = std::min(r.w_plus, r.w_minus);
  if (r.n <= kSignedRankExactMaxN && tie_term == 0.0) {
    r.exact = true;
    r.p = std::min(1.0, 2.0 * ExactSignedRankCdf(r.n, t_stat));
    return r;
  }
  const double mean = n * (n + 1) / 4.0;
  const double var = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0;
  r.z = std::max(0.0, std::fabs(r.w_plus - mean) - 0.5) / std::sqrt(var);
  const boost::math::normal_distribution<double> normal;
  r.p = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, r.z)));
  return r;
}

std::vector<double> HolmAdjust(const std::vector<double>& p) {
  const size_t m = p.size();
  std::vector<size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

}  // namespace perceptbench::evaluators
