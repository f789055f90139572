#include "experiments/runner/task_family.h"

#include "experiments/protocols/protocol_plan.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace {

std::shared_ptr<const Registries> BuiltinMethods() {
  auto registries = std::make_shared<Registries>();
  RegisterBuiltinMethods(*registries);
  return registries;
}

}  // namespace

FamilyRegistry::FamilyRegistry() : FamilyRegistry(BuiltinMethods()) {}

FamilyRegistry::FamilyRegistry(std::shared_ptr<const Registries> methods) : context_{std::move(methods)} {
  PB_CHECK(context_.methods != nullptr);
}

void FamilyRegistry::Add(const std::string& name, const std::string& description, FamilyFactory factory) {
  PB_CHECK(entries_.count(name) == 0) << "task family registered twice: " << name;
  entries_.emplace(name, Entry{description, std::move(factory)});
}

Result<std::unique_ptr<PlannedExperiment>> FamilyRegistry::Plan(const ExperimentSpec& spec) const {
  auto it = entries_.find(spec.task);
  if (it == entries_.end()) {
    std::string valid;
    for (const auto& [name, entry] : entries_) valid += (valid.empty() ? "" : ", ") + name;
    return spec.root.Child("task").value().Error("unknown task family '" + spec.task + "' (valid: " + valid + ")");
  }
  // protocol.sweep / protocol.folds expand into one variant per value and fold (protocols/).
  PB_ASSIGN_OR_RETURN(std::optional<ProtocolSpec> protocol, ReadProtocol(spec));
  if (protocol) return PlanWithProtocol(spec, *protocol, it->second.factory, context_);
  return it->second.factory(spec, context_);
}

std::map<std::string, std::string> FamilyRegistry::List() const {
  std::map<std::string, std::string> out;
  for (const auto& [name, entry] : entries_) out[name] = entry.description;
  return out;
}

}  // namespace perceptbench::experiments
