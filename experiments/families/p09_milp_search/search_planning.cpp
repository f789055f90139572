#include "experiments/families/p09_milp_search/search_planning.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <unistd.h>

#include "datasets/core/rng.h"
#include "experiments/evaluators/search_plan_metrics.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p09_milp_search/search_family.h"
#include "experiments/families/p09_milp_search/search_problem.h"
#include "methods/p09_milp_search/dmdp.h"
#include "methods/p09_milp_search/exact_plans.h"
#include "methods/register_builtin.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {

bool p09::RecordSolverOutcome(const SearchSolverStats& s, reports::ResultRow* row) {
  const auto& f = p09::Rows();
  f.solve_status.Set(row, s.solve_status);
  f.infeasible.Set(row, s.solve_status == "infeasible" ? 1 : 0);
  f.time_limit.Set(row, s.solve_status == "time_limit" ? 1 : 0);
  f.nodes.Set(row, double(s.nodes));
  f.variables.Set(row, s.variables);
  f.binaries.Set(row, s.binaries);
  f.model_rows.Set(row, s.rows);
  f.solver_calls.Set(row, s.solver_calls);
  f.stochastic_states.Set(row, s.stochastic_states);
  if (s.solve_status == "infeasible") return false;
  if (s.solve_status == "time_limit" && !s.has_incumbent) {
    row->message = "time_limit without an incumbent: no plan when the cap was reached (objects, mission time, "
                   "gap and optimum error are empty)";
    return false;
  }
  f.gap.Set(row, s.gap);
  return true;
}

namespace {

using p09::Rows;
using p09::SearchFamilyParams;
using p09::SearchMode;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The trial's reference: the DP over the DMDP (every T*(k)) and its time.
struct Reference {
  ::perceptbench::p09::DpTable table;
  double ms = 0.0;
};

class P09MilpSearch final : public PlannedExperiment {
 public:
  P09MilpSearch(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, SearchFamilyParams params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    for (const auto& m : p_.methods) planners_.push_back(methods_->search_planners.Create(m.name, m.params).value());
    PlanTrials();
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p09::AggregateSearchRows(rows, p_, groups_, report);
  }

  // Objects that cannot be placed min_object_spacing_m apart are bad input (exit 2, before any
  // trial runs): the layout of every world of the plan is made (grid and objects, no travel times).
  Status CheckLayouts(const ConfigNode& root) const {
    std::string last;
    for (const Trial& t : trials_) {
      if (t.world_id == last) continue;
      last = t.world_id;
      const Status laid_out = search_worlds::CheckSearchWorldLayout(WorldParams(t), WorldSeed(t));
      if (laid_out.ok() || laid_out.code() != StatusCode::kInvalidInput) continue;
      // The message starts with its key ("min_object_spacing_m: ..."); a key's node names it itself.
      const std::string what = laid_out.message() + " (" + t.world_id + ")";
      const std::string spacing_key = "min_object_spacing_m: ";
      auto world = root.OptionalChild("world");
      auto spacing = world ? world->OptionalChild("min_object_spacing_m") : std::nullopt;
      if (spacing && what.rfind(spacing_key, 0) == 0) return spacing->Error(what.substr(spacing_key.size()));
      if (world) return world->Error(what);
      auto objects = root.OptionalChild("objects");  // the default spacing: the object count is the cause
      return (objects ? *objects : root).Error("world." + what);
    }
    return Status::Ok();
  }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const Trial& t = trials_[index];
    const auto& f = Rows();
    kit::TrialRows rows(ids_[index], {{f.config.key(), t.config}, {f.group.key(), t.group}});
    Result<std::shared_ptr<const search_worlds::SearchWorld>> world = World(t);
    if (!world.ok()) return rows.FailAll(MethodLabels(p_.methods), world.status());
    SearchProblem problem = p09::ProblemOfWorld(**world);
    Reference ref;
    const auto t0 = Clock::now();
    Result<::perceptbench::p09::Dmdp> dmdp = ::perceptbench::p09::BuildDmdp(problem);
    if (!dmdp.ok()) return rows.FailAll(MethodLabels(p_.methods), dmdp.status());
    ref.table = ::perceptbench::p09::SolveDp(*dmdp, problem.num_objects);
    ref.ms = MsSince(t0);
    problem.r_min = t.r_min > 0 ? t.r_min : 1;
    if (t.t_max_fraction > 0) problem.t_max_s = t.t_max_fraction * ref.table.best_time_s[problem.num_objects];
    for (size_t m = 0; m < p_.methods.size(); ++m) rows.Add(RunMethod(m, t, **world, problem, ref, rows, context));
    return rows.Take();
  }

 private:
  struct Trial {
    int n, m, world;
    int r_min = 0;               // 0 in mode iterative
    double t_max_fraction = 0;   // > 0 in mode iterative
    std::string config, world_id, group;
  };

  void PlanTrials() {
    for (int n : p_.objects) {
      for (int m : p_.viewpoints) {
        const std::string config = "n=" + std::to_string(n) + "/m=" + std::to_string(m);
        std::vector<Trial> per_world_values;
        if (p_.mode == SearchMode::kIterative) {
          for (double f : p_.t_max_fractions) per_world_values.push_back({n, m, 0, 0, f, config, "", ""});
        } else {
          std::vector<int> rs = p_.r_min;
          if (rs.empty()) for (int r = 1; r <= n; ++r) rs.push_back(r);
          for (int r : rs) per_world_values.push_back({n, m, 0, r, 0.0, config, "", ""});
        }
        for (int k = 0; k < p_.worlds_per_config; ++k) {
          char world[32];
          std::snprintf(world, sizeof(world), "world=%02d", k);
          for (Trial t : per_world_values) {
            t.world = k;
            t.world_id = config + "/" + world;
            const std::string value = t.t_max_fraction > 0 ? "t_max=" + reports::FormatGeneralC(t.t_max_fraction)
                                                           : "r_min=" + std::to_string(t.r_min);
            t.group = config + "/" + value;
            if (std::find(groups_.begin(), groups_.end(), t.group) == groups_.end()) groups_.push_back(t.group);
            ids_.push_back(t.world_id + "/" + value);
            trials_.push_back(t);
          }
        }
      }
    }
  }

  search_worlds::SearchWorldParams WorldParams(const Trial& t) const {
    search_worlds::SearchWorldParams wp = p_.world;
    wp.num_objects = t.n;
    wp.viewpoints_per_object = t.m;
    return wp;
  }
  uint64_t WorldSeed(const Trial& t) const { return StreamSeed(spec_.seed, t.world_id, "search_world"); }

  // The world of a trial, made once per process and shared by its R_min / t_max trials.
  Result<std::shared_ptr<const search_worlds::SearchWorld>> World(const Trial& t) const {
    {
      std::lock_guard<std::mutex> lock(worlds_mutex_);
      auto it = worlds_.find(t.world_id);
      if (it != worlds_.end()) return it->second;
    }
    PB_ASSIGN_OR_RETURN(search_worlds::SearchWorld w, search_worlds::MakeSearchWorld(WorldParams(t), WorldSeed(t)));
    auto shared = std::make_shared<const search_worlds::SearchWorld>(std::move(w));
    std::lock_guard<std::mutex> lock(worlds_mutex_);
    return worlds_.emplace(t.world_id, shared).first->second;
  }

  // A planner of method m for this trial: the shared one, or with params.lp_file set (save_lp).
  std::unique_ptr<SearchPlanner> LpWritingPlanner(size_t m, const std::string& path) const {
    nlohmann::json params = planners_[m]->ParamsJson();
    if (!params.contains("lp_file")) return nullptr;
    params["lp_file"] = path;
    auto made = methods_->search_planners.Create(p_.methods[m].name, params);
    return made.ok() ? std::move(made).value() : nullptr;
  }

  SearchPlan Plan(size_t m, const SearchProblem& problem, WorkerContext& context, ResultRow* row) const {
    if (!p_.save_lp) return planners_[m]->Plan(problem);
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("pb_p09_" + std::to_string(::getpid()) + "_" + kit::IdSlug(row->trial_id + row->method) + ".lp"))
                                 .string();
    std::unique_ptr<SearchPlanner> writer = LpWritingPlanner(m, path);
    if (!writer) return planners_[m]->Plan(problem);
    SearchPlan plan = writer->Plan(problem);
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    std::filesystem::remove(path);
    auto stored = context.WriteArtifact(kit::IdSlug(row->method) + ".lp", bytes.str());
    if (stored.ok()) Rows().lp_file.Set(row, *stored);
    return plan;
  }

  ResultRow RunMethod(size_t m, const Trial& t, const search_worlds::SearchWorld& world, const SearchProblem& problem,
                      const Reference& ref, const kit::TrialRows& rows, WorkerContext& context) const {
    const auto& f = Rows();
    ResultRow row = rows.Start(p_.methods[m].label);
    f.method_name.Set(&row, p_.methods[m].name);
    f.world_seed.Set(&row, std::to_string(world.seed));
    f.n.Set(&row, t.n);
    f.m.Set(&row, t.m);
    f.dp.Set(&row, ref.ms);
    if (t.r_min > 0) f.r_min.Set(&row, t.r_min);
    if (t.t_max_fraction > 0) {
      f.t_max_fraction.Set(&row, t.t_max_fraction);
      f.t_max_s.Set(&row, problem.t_max_s);
    }
    const auto t0 = Clock::now();
    const SearchPlan plan = Plan(m, problem, context, &row);
    const double ms = MsSince(t0);
    f.plan.Set(&row, ms);
    const double solve_ms = plan.times.Has("solve") ? plan.times.Get("solve")
                            : plan.times.Has("dp")  ? plan.times.Get("dp")
                                                    : plan.times.TotalMs();
    f.solve.Set(&row, solve_ms);
    for (const auto& stage : plan.times.stages) f.stage.At("stage." + stage.stage).Set(&row, stage.ms);
    if (!plan.status.ok()) {
      kit::MarkFailed(&row, plan.status);
      return row;
    }
    RecordPlan(plan, t, problem, ref, &row);
    if (p_.maps) {
      auto path = context.WriteArtifact("map_" + kit::IdSlug(row.method) + ".png", p09::DrawSearchMap(world, plan.route));
      f.map.Set(&row, path.ok() ? *path : "");
    }
    return row;
  }

  static void RecordPlan(const SearchPlan& plan, const Trial& t, const SearchProblem& problem, const Reference& ref,
                         ResultRow* row) {
    const auto& f = Rows();
    const SearchSolverStats& s = plan.stats;
    if (!p09::RecordSolverOutcome(s, row)) return;
    f.objects.Set(row, double(plan.route.size()));
    std::string route;
    for (int v : plan.route) route += (route.empty() ? "" : " ") + std::to_string(v);
    f.route.Set(row, route);
    f.mission_time_s.Set(row, plan.time_s);
    if (t.r_min > 0 && t.r_min <= problem.num_objects) {
      const double dp_time = ref.table.best_time_s[t.r_min];
      f.dp_time_s.Set(row, dp_time);
      f.optimum_error_s.Set(row, std::abs(plan.time_s - dp_time));
      f.matches_dp.Set(row, evaluators::SameOptimum(plan.time_s, dp_time) ? 1 : 0);
      f.exact_r_min.Set(row, evaluators::VisitsExactly(problem.viewpoint_object, plan.route, t.r_min) ? 1 : 0);
      if (s.lp_relaxation != 0.0) f.root_gap.Set(row, evaluators::RootGap(s.lp_relaxation, -dp_time));
    }
    if (t.t_max_fraction > 0) {
      const int k = ::perceptbench::p09::DpMaxObjectsWithin(ref.table, problem.t_max_s);
      f.dp_objects.Set(row, k);
      f.dp_time_s.Set(row, ref.table.best_time_s[k]);
    }
  }

  ExperimentSpec spec_;
  SearchFamilyParams p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<std::unique_ptr<SearchPlanner>> planners_;  // one per p_.methods entry
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
  std::vector<std::string> groups_;
  mutable std::mutex worlds_mutex_;
  mutable std::map<std::string, std::shared_ptr<const search_worlds::SearchWorld>> worlds_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP09MilpSearch(const ExperimentSpec& spec, const FamilyContext& context) {
  SearchFamilyParams params;
  PB_RETURN_IF_ERROR(p09::ReadSearchParams(spec, *context.methods, &params));
  auto planned = std::make_unique<P09MilpSearch>(context.methods, spec, std::move(params));
  PB_RETURN_IF_ERROR(planned->CheckLayouts(spec.root));
  return std::unique_ptr<PlannedExperiment>(std::move(planned));
}

}  // namespace perceptbench::experiments
