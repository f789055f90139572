#include "experiments/families/kit/metric_sink.h"

#include "experiments/evaluators/timing_stats.h"

namespace perceptbench::experiments::kit {

void MetricSink::Add(const std::string& name, double value, reports::Direction direction) {
  reports::Metric m;
  m.name = name;
  m.value = value;
  m.direction = direction;
  report_->metrics.push_back(std::move(m));
}

namespace {

reports::Metric TimingMetric(const std::string& name, double value, const std::vector<double>& samples_ms) {
  reports::Metric t;
  t.name = name;
  t.value = value;
  t.direction = reports::Direction::kLowerIsBetter;
  t.is_timing = true;
  t.repeats = samples_ms;
  return t;
}

}  // namespace

void MetricSink::AddTiming(const std::string& name, double value, reports::Direction direction) {
  reports::Metric t = TimingMetric(name, value, {});
  t.direction = direction;
  report_->metrics.push_back(std::move(t));
}

void MetricSink::AddMeanTiming(const std::string& name, const std::vector<double>& samples_ms) {
  if (samples_ms.empty()) return;
  double s = 0;
  for (double x : samples_ms) s += x;
  report_->metrics.push_back(TimingMetric(name, s / samples_ms.size(), samples_ms));
}

void MetricSink::AddMedianTiming(const std::string& name, const std::vector<double>& samples_ms) {
  if (samples_ms.empty()) return;
  report_->metrics.push_back(TimingMetric(name, evaluators::Median(samples_ms), samples_ms));
}

void MetricSink::AddTiming(const std::string& name, double value, const std::vector<double>& samples) {
  report_->metrics.push_back(TimingMetric(name, value, samples));
}

}  // namespace perceptbench::experiments::kit
