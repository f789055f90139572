#include "experiments/families/p15_vosch/p15_common.h"

#include <algorithm>
#include <cmath>

#include "experiments/families/method_specs.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p15 {

Result<std::vector<MethodEntry>> ReadMethods(const ConfigNode& methods, const Registries& registries) {
  std::vector<MethodEntry> out;
  PB_ASSIGN_OR_RETURN(const std::vector<MethodSpec> specs,
                      ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        MethodEntry e;
                        static_cast<MethodSpec&>(e) = *m;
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

std::string Fixed(double v, int digits) {
  return std::isfinite(v) ? reports::FormatFixedC(v, digits) : std::string("n/a");
}

std::vector<std::string> Labels(const std::vector<MethodEntry>& methods) {
  std::vector<std::string> out;
  for (const auto& m : methods) out.push_back(m.label);
  return out;
}

namespace {

std::vector<std::string> Distinct(const std::vector<MethodEntry>& methods, std::string MethodEntry::*field) {
  std::vector<std::string> out;
  for (const auto& m : methods) {
    if (std::find(out.begin(), out.end(), m.*field) == out.end()) out.push_back(m.*field);
  }
  return out;
}

}  // namespace

std::vector<std::string> Descriptors(const std::vector<MethodEntry>& methods) {
  return Distinct(methods, &MethodEntry::descriptor);
}

std::vector<std::string> Classifiers(const std::vector<MethodEntry>& methods) {
  return Distinct(methods, &MethodEntry::classifier);
}

}  // namespace perceptbench::experiments::p15
