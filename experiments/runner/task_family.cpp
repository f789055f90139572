#include "experiments/runner/task_family.h"

#include <set>

#include "experiments/families/kit/head_to_head.h"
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

namespace {

// "a, b, c" of the first 12 names, then "... (n in all)".
std::string SomeNames(const std::set<std::string>& names) {
  std::string out;
  size_t k = 0;
  for (const auto& n : names) {
    if (k++ == 12) return out + ", ... (" + std::to_string(names.size()) + " in all)";
    out += (out.empty() ? "" : ", ") + n;
  }
  return out;
}

}  // namespace

Status CheckMetricNames(const ExperimentSpec& spec, const PlannedExperiment& plan) {
  const std::optional<std::vector<std::string>> listed = plan.MetricNames();
  if (!listed) return Status::Ok();
  const std::set<std::string> names(listed->begin(), listed->end());
  for (const auto& [metric, tolerance] : spec.tolerances) {
    if (!names.count(metric)) {
      return spec.root.Child("tolerances").value().Child(metric).value().Error(
          "tolerance for a metric this experiment does not report (its metrics: " + SomeNames(names) + ")");
    }
  }
  for (const auto& p : spec.published) {
    if (!p.metric.empty() && !names.count(p.metric)) {
      return InvalidInput(spec.file + ": paper.published: '" + p.quantity + "' names metric '" + p.metric +
                          "' that this experiment does not report (its metrics: " + SomeNames(names) + ")");
    }
  }
  return Status::Ok();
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
  std::unique_ptr<PlannedExperiment> plan;
  if (protocol) {
    PB_ASSIGN_OR_RETURN(plan, PlanWithProtocol(spec, *protocol, it->second.factory, context_));
  } else {
    PB_ASSIGN_OR_RETURN(plan, it->second.factory(spec, context_));
    PB_RETURN_IF_ERROR(CheckMetricNames(spec, *plan));
  }
  if (spec.head_to_head) PB_RETURN_IF_ERROR(kit::CheckHeadToHeadFields(*spec.head_to_head, plan->RowFields()));
  return plan;
}

std::map<std::string, std::string> FamilyRegistry::List() const {
  std::map<std::string, std::string> out;
  for (const auto& [name, entry] : entries_) out[name] = entry.description;
  return out;
}

}  // namespace perceptbench::experiments
