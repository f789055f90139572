// Summary statistics over repeated timings, and the process's peak memory.
// Conventions follow numpy so reports can be checked against a two-line Python script:
// quantiles use linear interpolation between order statistics (numpy.quantile's default `method="linear"`,
// Hyndman & Fan 1996 type 7); the median is the 0.5 quantile. Empty input gives NaN (documented, never UB);
// any NaN in the input gives NaN for every order statistic (numpy propagates NaN the same way).
#pragma once

#include <cstddef>
#include <vector>

namespace perceptbench::evaluators {

/// q-quantile of `values` with numpy's default linear interpolation: sort ascending into x[0..n-1],
/// h = (n - 1) q, result = x[floor(h)] + (h - floor(h)) (x[floor(h) + 1] - x[floor(h)]).
/// Returns NaN when `values` is empty or contains NaN. REQUIRES: 0 <= q <= 1 (checked: a programmer error).
double Quantile(std::vector<double> values, double q);

/// numpy.median: Quantile(values, 0.5). NaN when empty.
double Median(const std::vector<double>& values);

/// numpy.percentile(values, 90) = Quantile(values, 0.9). NaN when empty.
double P90(const std::vector<double>& values);

/// Arithmetic mean; NaN when empty.
double Mean(const std::vector<double>& values);

/// Smallest value ("best of N repeats", Google Benchmark style); NaN when empty or any value is NaN.
double Min(const std::vector<double>& values);

/// Largest value; NaN when empty or any value is NaN.
double Max(const std::vector<double>& values);

/// Sample standard deviation with the n - 1 denominator (numpy.std(ddof=1)); NaN when fewer than 2 values.
double SampleStddev(const std::vector<double>& values);

/// All of the above in one pass over a copy (one sort). Units are the caller's (seconds in reports).
struct TimingSummary {
  size_t count = 0;
  double mean = 0.0;
  double median = 0.0;
  double p90 = 0.0;
  double min = 0.0;
  double max = 0.0;
  double stddev = 0.0;  // sample (n - 1); NaN for count < 2
};

/// Summary of repeated timings; every field is NaN (count 0) for empty input.
TimingSummary SummarizeTimings(const std::vector<double>& values);

/// Peak resident set size of this process so far, MiB: getrusage(RUSAGE_SELF).ru_maxrss, which Linux reports
/// in KiB, divided by 1024. NaN if getrusage fails. The value is monotone over the process lifetime, so it
/// bounds (not isolates) the memory of one stage; run a stage in a fresh process to isolate it.
double PeakMemoryMiB();

}  // namespace perceptbench::evaluators
