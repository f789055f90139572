#include "experiments/families/method_specs.h"

namespace perceptbench::experiments {

Result<std::vector<MethodSpec>> ReadMethodSpecs(
    const ConfigNode& methods, const std::function<Status(const ConfigNode& item, MethodSpec* spec)>& per_item) {
  PB_ASSIGN_OR_RETURN(auto items, methods.Elements());
  if (items.empty()) return methods.Error("list at least one method");
  std::vector<MethodSpec> specs;
  for (const auto& item : items) {
    MethodSpec m;
    PB_ASSIGN_OR_RETURN(ConfigNode name, item.Child("name"));
    PB_ASSIGN_OR_RETURN(m.name, name.AsString());
    m.label = m.name;
    PB_RETURN_IF_ERROR(item.Read("label", &m.label));
    if (!IsValidMethodName(m.label)) {
      return item.Error("label '" + m.label + "' is not snake_case ([a-z][a-z0-9_]*; it names result columns)");
    }
    if (auto params = item.OptionalChild("params")) {
      params->AcceptSubtree();  // the method's own FromJson rejects unknown keys (per_item creates it)
      m.params = nlohmann::json::parse(params->ToJsonText());
    }
    for (const auto& other : specs) {
      if (other.label == m.label) {
        return item.Error("method label '" + m.label + "' listed twice (give each entry a distinct label:)");
      }
    }
    if (per_item) PB_RETURN_IF_ERROR(per_item(item, &m));
    specs.push_back(std::move(m));
  }
  return specs;
}

}  // namespace perceptbench::experiments
