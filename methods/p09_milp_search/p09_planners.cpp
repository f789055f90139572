#include "methods/p09_milp_search/p09_planners.h"

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/params_codec.h"
#include "methods/p09_milp_search/dmdp.h"
#include "methods/p09_milp_search/exact_plans.h"
#include "methods/p09_milp_search/formulations.h"

namespace perceptbench::p09 {
namespace {

enum class Formulation { kMilp7, kLp2Eq4, kMilp13 };

SearchPlan RoutePlan(const SearchProblem& problem, std::vector<int> route) {
  SearchPlan plan;
  for (int v : route) plan.objects.push_back(problem.viewpoint_object[v]);
  plan.time_s = RouteTime(problem, route);
  plan.route = std::move(route);
  return plan;
}

SearchPlan Failed(Status status) {
  SearchPlan plan;
  plan.stats.solve_status = "error";
  plan.status = std::move(status);
  return plan;
}

// The DMDP of `problem`, its build time recorded as stage "dmdp".
Result<Dmdp> TimedDmdp(const SearchProblem& problem, StageTimes* times) {
  ScopedStageTimer timer(times, "dmdp");
  return BuildDmdp(problem);
}

// A planner with a registered name and params P (Name, ParamsJson).
template <class P>
class PlannerWithParams : public SearchPlanner {
 public:
  PlannerWithParams(std::string name, P params) : name_(std::move(name)), params_(std::move(params)) {}
  std::string Name() const override { return name_; }
  nlohmann::json ParamsJson() const override { return params::ToJson(params_); }

 protected:
  const P& params() const { return params_; }

 private:
  std::string name_;
  P params_;
};

LinearModel Build(Formulation f, const Dmdp& dmdp, int r_min, double big_m) {
  switch (f) {
    case Formulation::kMilp7: return BuildMilp7(dmdp, r_min);
    case Formulation::kLp2Eq4: return BuildLp2Eq4(dmdp, r_min);
    case Formulation::kMilp13: return BuildMilp13(dmdp, r_min, big_m);
  }
  return BuildMilp7(dmdp, r_min);
}

// MILP.7 / LP.2 + Eq. 4 / [13] on one problem: build, (write), solve, follow x from s0.
class ModelPlanner : public PlannerWithParams<MilpPlannerParams> {
 public:
  ModelPlanner(std::string name, Formulation formulation, MilpSolver solver, MilpPlannerParams params)
      : PlannerWithParams(std::move(name), std::move(params)), formulation_(formulation), solver_(solver) {}

  SearchPlan Plan(const SearchProblem& problem) const override {
    StageTimes times;
    Result<Dmdp> dmdp = TimedDmdp(problem, &times);
    if (!dmdp.ok()) return Failed(dmdp.status());
    ScopedStageTimer build_timer(&times, "build");
    const LinearModel model = Build(formulation_, *dmdp, problem.r_min, params().big_m);
    build_timer.Stop();
    if (!params().lp_file.empty()) {
      const Status written = WriteCplexLp(model, params().lp_file);
      if (!written.ok()) return Failed(written);
    }
    SolveOptions options;
    options.time_limit_s = params().time_limit_s;
    options.relax = formulation_ == Formulation::kLp2Eq4;
    ScopedStageTimer solve_timer(&times, "solve");
    Result<SolveResult> solved = SolveModel(model, solver_, options);
    solve_timer.Stop();
    if (!solved.ok()) return Failed(solved.status());
    SearchPlan plan = Extract(problem, *dmdp, *solved);
    plan.stats.variables = model.num_columns();
    plan.stats.binaries = model.num_integers();
    plan.stats.rows = model.num_rows();
    if (params().lp_relaxation && formulation_ != Formulation::kLp2Eq4) {
      SolveOptions relax = options;
      relax.relax = true;
      ScopedStageTimer relax_timer(&times, "lp_relaxation");
      Result<SolveResult> lp = SolveModel(model, solver_, relax);
      if (lp.ok() && lp->has_solution) plan.stats.lp_relaxation = lp->objective;
    }
    plan.times = times;
    return plan;
  }

 private:
  SearchPlan Extract(const SearchProblem& problem, const Dmdp& dmdp, const SolveResult& solved) const {
    SearchPlan plan;
    if (solved.has_solution) {
      const std::vector<double> x(solved.x.begin(), solved.x.begin() + dmdp.num_actions());
      const FollowedPath path = FollowPath(dmdp, x, formulation_ == Formulation::kLp2Eq4 ? 1e-7 : 0.5);
      plan = RoutePlan(problem, path.route);
      plan.stats.stochastic_states = CountStochasticStates(dmdp, x);
      if (!path.reaches_final) plan.status = InternalError(Name() + ": x does not lead from s0 to the final state");
    }
    plan.stats.solve_status = solved.status;
    plan.stats.has_incumbent = solved.has_solution;
    plan.stats.objective = solved.objective;
    plan.stats.best_bound = solved.best_bound;
    plan.stats.gap = solved.has_solution ? std::abs(solved.objective - solved.best_bound) /
                                               std::max(1e-9, std::abs(solved.objective))
                                         : 0.0;
    plan.stats.nodes = solved.nodes;
    plan.stats.solver_calls = 1;
    return plan;
  }

  Formulation formulation_;
  MilpSolver solver_;
};

class DpPlanner : public PlannerWithParams<DpPlannerParams> {
 public:
  explicit DpPlanner(DpPlannerParams params) : PlannerWithParams("p09_dp", std::move(params)) {}
  SearchPlan Plan(const SearchProblem& problem) const override {
    StageTimes times;
    Result<Dmdp> dmdp = TimedDmdp(problem, &times);
    if (!dmdp.ok()) return Failed(dmdp.status());
    ScopedStageTimer dp_timer(&times, "dp");
    const DpTable table = SolveDp(*dmdp, problem.num_objects);
    const int k = params().budget == DpBudget::kRmin ? problem.r_min : DpMaxObjectsWithin(table, problem.t_max_s);
    dp_timer.Stop();
    SearchPlan plan;
    if (k > problem.num_objects || !std::isfinite(table.best_time_s[k])) {
      plan.stats.solve_status = "infeasible";
    } else {
      plan = RoutePlan(problem, DpRoute(*dmdp, table, k));
      plan.stats.solve_status = plan.route.empty() ? "stop" : "optimal";
      plan.stats.objective = -plan.time_s;
      plan.stats.best_bound = plan.stats.objective;
    }
    plan.times = times;
    return plan;
  }

};

class GreedyPlanner : public PlannerWithParams<GreedyPlannerParams> {
 public:
  explicit GreedyPlanner(GreedyPlannerParams params) : PlannerWithParams("p09_greedy", std::move(params)) {}
  SearchPlan Plan(const SearchProblem& problem) const override {
    const Status valid = ValidateSearchProblem(problem);
    if (!valid.ok()) return Failed(valid);
    StageTimes times;
    ScopedStageTimer timer(&times, "greedy");
    SearchPlan plan = RoutePlan(problem, GreedyRoute(problem, problem.t_max_s));
    timer.Stop();
    plan.stats.solve_status = plan.route.empty() ? "stop" : "feasible";
    plan.stats.objective = -plan.time_s;
    plan.times = times;
    return plan;
  }

};

class IterativePlanner : public PlannerWithParams<IterativePlannerParams> {
 public:
  explicit IterativePlanner(IterativePlannerParams params) : PlannerWithParams("p09_iterative", std::move(params)) {}
  SearchPlan Plan(const SearchProblem& problem) const override {
    StageTimes times;
    Result<Dmdp> dmdp = TimedDmdp(problem, &times);
    if (!dmdp.ok()) return Failed(dmdp.status());
    ScopedStageTimer build_timer(&times, "build");
    LinearModel model = BuildMilp7(*dmdp, 1);  // Alg. 1 line 1: generate once, then set the R_min row
    build_timer.Stop();
    SolveOptions options;
    options.time_limit_s = params().time_limit_s;
    const ConstrainedSolve solve = [&](int r_min) -> Result<ConstrainedPlan> {
      model.rows.back().lower = r_min;  // the reward row (Eq. 4)
      ScopedStageTimer solve_timer(&times, "solve");
      Result<SolveResult> solved = SolveModel(model, params().solver, options);
      if (!solved.ok()) return solved.status();
      ConstrainedPlan c;
      c.status = solved->status;
      c.nodes = solved->nodes;
      c.has_plan = solved->has_solution;
      if (c.has_plan) {
        c.route = FollowPath(*dmdp, solved->x).route;
        c.time_s = RouteTime(problem, c.route);
      }
      return c;
    };
    Result<IterativeResult> run = RunAlgorithm1(problem.num_objects, problem.t_max_s, params().schedule, solve);
    if (!run.ok()) return Failed(run.status());
    SearchPlan plan = RoutePlan(problem, run->route);
    plan.stats.solve_status = run->route.empty() ? "stop" : (run->any_time_limit ? "time_limit" : "optimal");
    plan.stats.objective = -plan.time_s;
    plan.stats.nodes = run->nodes;
    plan.stats.solver_calls = static_cast<int>(run->r_min_tried.size());
    plan.stats.variables = model.num_columns();
    plan.stats.binaries = model.num_integers();
    plan.stats.rows = model.num_rows();
    plan.times = times;
    return plan;
  }

};

using Factory = MethodRegistry<SearchPlanner>::Factory;

Factory ModelFactory(std::string name, Formulation formulation, MilpSolver solver) {
  return [=](const nlohmann::json& j) -> Result<std::unique_ptr<SearchPlanner>> {
    Result<MilpPlannerParams> p = params::FromJson<MilpPlannerParams>(j);
    if (!p.ok()) return p.status();
    return std::unique_ptr<SearchPlanner>(std::make_unique<ModelPlanner>(name, formulation, solver, p.value()));
  };
}

}  // namespace

Status MilpPlannerParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireGreater("time_limit_s", time_limit_s, 0.0));
  return params::RequireGreater("big_m", big_m, 0.0);
}

Status IterativePlannerParams::Validate() const {
  return params::RequireGreater("time_limit_s", time_limit_s, 0.0);
}

void RegisterP09Planners(MethodRegistry<SearchPlanner>& registry) {
  registry.Add("p09_milp7_cbc", "p09: MILP.7 (binary occupation measures, gamma = 1, Theorem 1) solved by COIN-OR CBC",
               ModelFactory("p09_milp7_cbc", Formulation::kMilp7, MilpSolver::kCbc));
  registry.Add("p09_milp7_glpk", "p09: MILP.7 solved by GLPK glp_intopt",
               ModelFactory("p09_milp7_glpk", Formulation::kMilp7, MilpSolver::kGlpk));
  registry.Add("p09_milp13_cbc", "p09: [13]'s LP.2 + Eq. 4 + Eq. 6 (continuous x, binary Delta, big-M X) solved by CBC",
               ModelFactory("p09_milp13_cbc", Formulation::kMilp13, MilpSolver::kCbc));
  registry.Add("p09_lp", "p09: LP.2 + Eq. 4 (GLPK simplex); policy by Eq. 3, may be stochastic (route: largest x)",
               ModelFactory("p09_lp", Formulation::kLp2Eq4, MilpSolver::kGlpk));
  registry.Add("p09_dp", "p09 reference (harness): exact DP over the DMDP in topological order (no MILP)",
               &params::CreateMethod<SearchPlanner, DpPlanner, DpPlannerParams>);
  registry.Add("p09_iterative", "p09 Alg. 1: MILP.7 for R_min = 1, 2, ... (schedule linear|top_first|binary) "
               "within t_max; returns the last plan within t_max",
               &params::CreateMethod<SearchPlanner, IterativePlanner, IterativePlannerParams>);
  registry.Add("p09_greedy", "p09 baseline (harness): greedy nearest viewpoint while the return fits t_max",
               &params::CreateMethod<SearchPlanner, GreedyPlanner, GreedyPlannerParams>);
}

}  // namespace perceptbench::p09
