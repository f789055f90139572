// A task family turns an experiment file into trials, runs one trial, and aggregates rows into the
// report (tables, metrics, figures). Families are registered explicitly in RegisterBuiltinFamilies.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/runner/worker_context.h"
#include "experiments/spec/experiment_spec.h"
#include "reports/result_model.h"

namespace perceptbench {
struct Registries;  // methods/register_builtin.h
}
namespace perceptbench::experiments::kit {
class RowSchema;  // experiments/families/kit/row_schema.h
}

namespace perceptbench::experiments {

/// A validated, planned experiment. RunTrial is called concurrently from worker threads (one
/// WorkerContext per thread) and must depend only on (spec, trial index), never on thread or order.
class PlannedExperiment {
 public:
  virtual ~PlannedExperiment() = default;
  /// Stable trial ids in plan order, e.g. "model=mug_01". Unique; sharding and resume key on them.
  virtual const std::vector<std::string>& TrialIds() const = 0;
  /// Runs one trial; one row per (trial, method). A failure is a row with status failed, not a throw.
  virtual std::vector<reports::ResultRow> RunTrial(size_t index, WorkerContext& context) const = 0;
  /// Fills metrics, comparisons, tables and figures from all rows (in plan order).
  virtual Status Aggregate(const std::vector<reports::ResultRow>& rows, reports::ExperimentReport* report) const = 0;
  /// The declared columns of the rows (families built on experiments/families/kit); nullptr where a
  /// family declares none. The runner checks every row of a declaring family against it.
  virtual const kit::RowSchema* RowFields() const { return nullptr; }
  /// Every metric name Aggregate can report, where the family knows them before seeing rows; the
  /// planner then checks `tolerances` and `paper.published` names before any work. nullopt: those
  /// names are checked when the report is built.
  virtual std::optional<std::vector<std::string>> MetricNames() const { return std::nullopt; }
};

/// `tolerances` and `paper.published` metric names of `spec` that `plan` does not report (where it
/// lists its metrics): an error naming the entry and some valid names. FamilyRegistry::Plan runs it.
Status CheckMetricNames(const ExperimentSpec& spec, const PlannedExperiment& plan);

/// What every family's planner is handed: the method registries, built once per FamilyRegistry and
/// shared by every plan (a plan keeps the pointer for as long as it creates methods).
struct FamilyContext {
  std::shared_ptr<const Registries> methods;
};

/// Validates the family's keys of the spec and plans the trials; no heavy work here.
using FamilyFactory =
    std::function<Result<std::unique_ptr<PlannedExperiment>>(const ExperimentSpec&, const FamilyContext&)>;

class FamilyRegistry {
 public:
  /// With every built-in method registered (RegisterBuiltinMethods).
  FamilyRegistry();
  /// With the given method registries (tests register their own methods).
  explicit FamilyRegistry(std::shared_ptr<const Registries> methods);
  /// Adds a family; a duplicate name is a programmer error.
  void Add(const std::string& name, const std::string& description, FamilyFactory factory);
  /// Plans `spec` with the family named spec.task; an unknown name lists the valid ones.
  Result<std::unique_ptr<PlannedExperiment>> Plan(const ExperimentSpec& spec) const;
  /// name -> description, sorted.
  std::map<std::string, std::string> List() const;

 private:
  struct Entry {
    std::string description;
    FamilyFactory factory;
  };
  FamilyContext context_;
  std::map<std::string, Entry> entries_;
};

/// Every built-in family (render_check, ...). Explicit: no static self-registration.
void RegisterBuiltinFamilies(FamilyRegistry& registry);

}  // namespace perceptbench::experiments
