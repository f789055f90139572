#include "experiments/families/p15_vosch/p15_common.h"

#include <cmath>

#include "experiments/families/method_specs.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p15 {

Result<std::vector<MethodEntry>> ReadMethods(const ConfigNode& methods, const Registries& registries) {
  std::vector<MethodEntry> out;
  PB_ASSIGN_OR_RETURN(const std::vector<MethodSpec> specs,
                      ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        MethodEntry e;
                        e.name = m->name;
                        e.label = m->label;
                        e.params = m->params;
                        PB_RETURN_IF_ERROR(item.Read("descriptor", &e.descriptor));
                        PB_RETURN_IF_ERROR(item.Read("classifier", &e.classifier));
                        if (e.descriptor.empty()) e.descriptor = e.label;
                        PB_RETURN_IF_ERROR(CheckCreatable(registries.classifiers, *m, item));
                        out.push_back(std::move(e));
                        return Status::Ok();
                      }));
  (void)specs;  // `out` holds the same entries plus the paper's layout coordinates
  return out;
}

Result<std::unique_ptr<ObjectClassifier>> CreateMethod(const MethodEntry& entry, const Registries& registries) {
  return registries.classifiers.Create(entry.name, entry.params);
}

std::string Fixed(double v, int digits) {
  return std::isfinite(v) ? reports::FormatFixedC(v, digits) : std::string("n/a");
}

void AddPctMetric(const std::string& name, double value, reports::ExperimentReport* report) {
  reports::Metric m;
  m.name = name;
  m.value = value;
  m.direction = reports::Direction::kHigherIsBetter;
  report->metrics.push_back(std::move(m));
}

}  // namespace perceptbench::experiments::p15
