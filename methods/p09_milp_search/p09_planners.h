// Paper p09 (title and authors not in the extraction): time-limited object search as a constrained
// deterministic MDP (Sec. III-B) solved as MILP.7 (Theorem 1), the formulations it is compared with
// (LP.2 + Eq. 4; [13]'s LP.2 + Eq. 4 + Eq. 6), Alg. 1, and the harness's DP reference and greedy
// baseline, all SearchPlanners (methods/api/search_planner.h). CBC and GLPK stand in for CPLEX.
#pragma once

#include <array>
#include <string>
#include <utility>

#include "datasets/core/status.h"
#include "methods/api/method_registry.h"
#include "methods/api/search_planner.h"
#include "methods/p09_milp_search/iterative.h"
#include "methods/p09_milp_search/lp_solvers.h"

namespace perceptbench::p09 {

inline std::array<std::pair<MilpSolver, const char*>, 2> EnumNames(MilpSolver) {
  return {{{MilpSolver::kCbc, "cbc"}, {MilpSolver::kGlpk, "glpk"}}};
}
inline std::array<std::pair<RminSchedule, const char*>, 3> EnumNames(RminSchedule) {
  return {{{RminSchedule::kLinear, "linear"}, {RminSchedule::kTopFirst, "top_first"}, {RminSchedule::kBinary, "binary"}}};
}

/// What the DP reference optimises: the constrained problem of MILP.7 (at least problem.r_min objects
/// in minimal time) or the Alg. 1 question (most objects within problem.t_max_s, then least time).
enum class DpBudget { kRmin, kTmax };
inline std::array<std::pair<DpBudget, const char*>, 2> EnumNames(DpBudget) {
  return {{{DpBudget::kRmin, "r_min"}, {DpBudget::kTmax, "t_max"}}};
}

/// MILP.7, LP.2 + Eq. 4 and [13]'s MILP (uses problem.r_min).
struct MilpPlannerParams {
  // Cap per solve, seconds (the paper used CPLEX defaults, no cap; 120 s is the Fig. 2 cap).
  double time_limit_s = 120.0;
  // Big-M X of [13]'s Eq. 6 (only p09_milp13_cbc): 1 bounds every flow since gamma = 1 (p09 note E9.3).
  double big_m = 1.0;
  // When set, the model is also written there in CPLEX-LP format (before the solve).
  std::string lp_file;
  // Also solve the model's LP relaxation (GLPK simplex) for stats.lp_relaxation (the root gap).
  bool lp_relaxation = false;
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("time_limit_s", time_limit_s);
    f("big_m", big_m);
    f("lp_file", lp_file);
    f("lp_relaxation", lp_relaxation);
  }
};

struct DpPlannerParams {
  DpBudget budget = DpBudget::kRmin;
  Status Validate() const { return Status::Ok(); }
  template <class F>
  void VisitFields(F&& f) {
    f("budget", budget);
  }
};

/// Alg. 1 over MILP.7 (uses problem.t_max_s).
struct IterativePlannerParams {
  RminSchedule schedule = RminSchedule::kLinear;  // Alg. 1 line 6 as printed
  MilpSolver solver = MilpSolver::kCbc;
  double time_limit_s = 120.0;  // cap per MILP solve, seconds
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("schedule", schedule);
    f("solver", solver);
    f("time_limit_s", time_limit_s);
  }
};

/// Greedy nearest viewpoint within t_max (uses problem.t_max_s); no params.
struct GreedyPlannerParams {
  Status Validate() const { return Status::Ok(); }
  template <class F>
  void VisitFields(F&&) {}
};

/// Registers p09_milp7_cbc, p09_milp7_glpk, p09_milp13_cbc, p09_lp, p09_dp, p09_iterative and
/// p09_greedy.
void RegisterP09Planners(MethodRegistry<SearchPlanner>& registry);

}  // namespace perceptbench::p09
