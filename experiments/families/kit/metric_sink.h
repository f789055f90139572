// Adds headline metrics to a report: accuracy-type values with their direction, and timings with
// their per-sample values (compare tests timings by ratio of medians over those samples).
#pragma once

#include <string>
#include <vector>

#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

class MetricSink {
 public:
  explicit MetricSink(reports::ExperimentReport* report) : report_(report) {}
  /// A metric named `name` (unique in the experiment; tolerances and paper.published refer to it).
  void Add(const std::string& name, double value, reports::Direction direction);
  /// A timing-derived metric (a time, or a rate such as views per second) with its direction; compare
  /// treats it as a timing.
  void AddTiming(const std::string& name, double value, reports::Direction direction);
  /// A timing metric (lower is better) whose value is the mean of `samples_ms`; nothing when empty.
  void AddMeanTiming(const std::string& name, const std::vector<double>& samples_ms);
  /// The same with the median of `samples_ms` as the value (robust to a first-call warm-up).
  void AddMedianTiming(const std::string& name, const std::vector<double>& samples_ms);
  /// A timing metric (lower is better) of `value` with its per-sample values `samples` (same unit as
  /// `value`), for a value that is neither their mean nor their median (e.g. total time / total points).
  void AddTiming(const std::string& name, double value, const std::vector<double>& samples);

 private:
  reports::ExperimentReport* report_;
};

}  // namespace perceptbench::experiments::kit
