#include "experiments/families/kit/metric_sink.h"

namespace perceptbench::experiments::kit {

void MetricSink::Add(const std::string& name, double value, reports::Direction direction) {
  reports::Metric m;
  m.name = name;
  m.value = value;
  m.direction = direction;
  report_->metrics.push_back(std::move(m));
}

void MetricSink::AddMeanTiming(const std::string& name, const std::vector<double>& samples_ms) {
  if (samples_ms.empty()) return;
  reports::Metric t;
  t.name = name;
  double s = 0;
  for (double x : samples_ms) s += x;
  t.value = s / samples_ms.size();
  t.direction = reports::Direction::kLowerIsBetter;
  t.is_timing = true;
  t.repeats = samples_ms;
  report_->metrics.push_back(std::move(t));
}

void MetricSink::AddTiming(const std::string& name, double value, std::vector<double> samples) {
  reports::Metric t;
  t.name = name;
  t.value = value;
  t.direction = reports::Direction::kLowerIsBetter;
  t.is_timing = true;
  t.repeats = std::move(samples);
  report_->metrics.push_back(std::move(t));
}

}  // namespace perceptbench::experiments::kit
