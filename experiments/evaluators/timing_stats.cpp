#include "experiments/evaluators/timing_stats.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "datasets/core/check.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool HasNaN(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
}

// Linear-interpolation quantile of an already sorted, NaN-free, non-empty vector.
double SortedQuantile(const std::vector<double>& sorted, double q) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

}  // namespace

double Quantile(std::vector<double> values, double q) {
  PB_CHECK(q >= 0.0 && q <= 1.0) << "quantile " << q << " outside [0, 1]";
  if (values.empty() || HasNaN(values)) return kNaN;  // also keeps std::sort away from NaN (no strict weak order)
  std::sort(values.begin(), values.end());
  return SortedQuantile(values, q);
}

double Median(const std::vector<double>& values) { return Quantile(values, 0.5); }

double P90(const std::vector<double>& values) { return Quantile(values, 0.9); }

double Mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double Min(const std::vector<double>& values) {
  if (values.empty() || HasNaN(values)) return kNaN;
  return *std::min_element(values.begin(), values.end());
}

double Max(const std::vector<double>& values) {
  if (values.empty() || HasNaN(values)) return kNaN;
  return *std::max_element(values.begin(), values.end());
}

double SampleStddev(const std::vector<double>& values) {
  if (values.size() < 2) return kNaN;
  const double mean = Mean(values);
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(values.size() - 1));
}

TimingSummary SummarizeTimings(const std::vector<double>& values) {
  TimingSummary s;
  s.count = values.size();
  s.mean = Mean(values);
  s.stddev = SampleStddev(values);
  if (values.empty() || HasNaN(values)) {
    s.median = s.p90 = s.min = s.max = kNaN;
    return s;
  }
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.median = SortedQuantile(sorted, 0.5);
  s.p90 = SortedQuantile(sorted, 0.9);
  s.min = sorted.front();
  s.max = sorted.back();
  return s;
}

double PeakMemoryMiB() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return kNaN;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: ru_maxrss in KiB
}

}  // namespace perceptbench::evaluators
