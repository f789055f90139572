#include "experiments/families/p15_vosch/p15_common.h"

#include <cmath>
#include <cstdio>

namespace perceptbench::experiments::p15 {

Result<std::vector<MethodEntry>> ReadMethods(const ConfigNode& methods, const Registries& registries) {
  PB_ASSIGN_OR_RETURN(auto items, methods.Elements());
  if (items.empty()) return methods.Error("list at least one method");
  std::vector<MethodEntry> out;
  for (const auto& item : items) {
    MethodEntry m;
    PB_ASSIGN_OR_RETURN(ConfigNode name, item.Child("name"));
    PB_ASSIGN_OR_RETURN(m.name, name.AsString());
    m.label = m.name;
    PB_RETURN_IF_ERROR(item.Read("label", &m.label));
    PB_RETURN_IF_ERROR(item.Read("descriptor", &m.descriptor));
    PB_RETURN_IF_ERROR(item.Read("classifier", &m.classifier));
    if (m.descriptor.empty()) m.descriptor = m.label;
    if (auto params = item.OptionalChild("params")) {
      params->AcceptSubtree();  // the method's own FromJson rejects unknown keys, checked below
      m.params = nlohmann::json::parse(params->ToJsonText());
    }
    auto made = registries.classifiers.Create(m.name, m.params);
    if (!made.ok()) return item.Error(made.status().message());
    for (const auto& other : out) {
      if (other.label == m.label) return item.Error("method label '" + m.label + "' listed twice (give a distinct label)");
    }
    out.push_back(std::move(m));
  }
  return out;
}

Result<std::unique_ptr<ObjectClassifier>> CreateMethod(const MethodEntry& entry, const Registries& registries) {
  return registries.classifiers.Create(entry.name, entry.params);
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

void AddPctMetric(const std::string& name, double value, reports::ExperimentReport* report) {
  reports::Metric m;
  m.name = name;
  m.value = value;
  m.direction = reports::Direction::kHigherIsBetter;
  report->metrics.push_back(std::move(m));
}

}  // namespace perceptbench::experiments::p15
