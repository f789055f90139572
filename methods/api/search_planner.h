// Task family "search planning": which viewpoints to visit, in what order, to identify candidate
// objects under a time limit (p09's object search; shared with p12). A problem is a start location,
// viewpoint groups (one group per candidate object) and a travel-time matrix; a plan is a route that
// starts and ends at the start location and observes at most one viewpoint per object.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <limits>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// One planning instance. Locations: 0 = the start (robot pose, where the mission ends), 1 + v =
/// viewpoint v. Times in seconds.
struct SearchProblem {
  int num_objects = 0;
  /// Object index (0 .. num_objects - 1) of each viewpoint; several viewpoints per object.
  std::vector<int> viewpoint_object;
  /// (1 + V) x (1 + V) row-major travel times between locations, seconds, finite and >= 0
  /// (infinity marks an unreachable pair).
  std::vector<double> travel_s;
  double recognition_s = 5.0;  // time of one observation (identification), seconds
  /// Budget. Planners of the constrained problem (MILP.7, LP, [13], DP) use r_min: identify at
  /// least r_min objects in minimal time. Planners under a mission time (Alg. 1, greedy) use t_max_s.
  int r_min = 1;
  double t_max_s = std::numeric_limits<double>::infinity();

  int num_viewpoints() const { return static_cast<int>(viewpoint_object.size()); }
  int num_locations() const { return num_viewpoints() + 1; }
  /// Travel time from location a to location b (0 = start, 1 + v = viewpoint v), seconds.
  double Travel(int a, int b) const { return travel_s[static_cast<size_t>(a) * num_locations() + b]; }
};

/// Shape checks of a problem (sizes, object indices, finite non-negative times, every object has a
/// viewpoint); the message names the field.
Status ValidateSearchProblem(const SearchProblem& problem);

/// Solver bookkeeping of one Plan call (zero / empty when not applicable).
struct SearchSolverStats {
  /// "optimal", "time_limit" (capped solve, incumbent kept), "infeasible", "feasible" (a heuristic's
  /// plan, no optimality claim), "stop" (nothing fits the budget), "error".
  std::string solve_status;
  double objective = 0.0;      // the model's objective (sum C x, negative seconds)
  double best_bound = 0.0;     // solver's bound on the objective
  double gap = 0.0;            // |objective - best_bound| / max(1e-9, |objective|)
  double lp_relaxation = 0.0;  // objective of the model's LP relaxation (0 when not computed)
  long long nodes = 0;         // branch-and-bound nodes
  int variables = 0;           // model columns
  int binaries = 0;            // integer (binary) columns
  int rows = 0;                // model rows
  int solver_calls = 0;        // MILP / LP solves (Alg. 1 makes several)
  /// States of the model whose action distribution puts positive mass on two or more actions (the
  /// LP's stochastic policy, Eq. 3); 0 for deterministic plans.
  int stochastic_states = 0;
  /// False when a capped solve ("time_limit") ended without an incumbent: the plan's route, objects
  /// and time_s are empty / 0 and mean nothing, and gap is undefined.
  bool has_incumbent = true;
};

/// What Plan returns. `route` lists viewpoint indices in visit order (the robot returns to the start
/// after the last); `objects` the identified object of each. An empty route is the "stop" plan.
struct SearchPlan {
  std::vector<int> route;
  std::vector<int> objects;
  double time_s = 0.0;  // mission time: travel + recognition + return to the start, seconds
  SearchSolverStats stats;
  Status status;  // not ok: bad problem or a solver failure (message names why)
  StageTimes times;  // e.g. build, solve, dp
};

/// Mission time of `route` on `problem` (travel + recognition per stop + return), seconds.
double RouteTime(const SearchProblem& problem, const std::vector<int>& route);

/// A search planner. Made by its registered factory from JSON params (method_registry.h).
/// Thread safety: Plan is const and may be called concurrently.
class SearchPlanner {
 public:
  virtual ~SearchPlanner() = default;
  /// The registered, stable snake_case name (e.g. "p09_milp7_cbc").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Plans one problem. Never throws; a bad problem gives a non-ok status.
  virtual SearchPlan Plan(const SearchProblem& problem) const = 0;
};

}  // namespace perceptbench
