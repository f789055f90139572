// p09 Alg. 1 (iterative MILP, Sec. VI): solve the constrained problem for a sequence of R_min
// values and return the plan with the most objects whose mission time fits t_max.
// The printed loop returns the plan that broke the limit; we return the last plan within t_max, and
// "stop" (the empty plan) when already R_min = 1 does not fit (p09 note Sec. 2.8).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::p09 {

/// Order of the R_min values (T*(R_min) never decreases, so every schedule finds the same largest
/// feasible R_min when every solve is exact):
///   linear     R_min = 1, 2, ... until the time exceeds t_max or R_min > n (Alg. 1 as printed);
///   top_first  R_min = n first (with plenty of time one solve suffices, Sec. VI), then linear;
///   binary     bisection over R_min in [0, n]: at most ceil(log2(n + 1)) solves.
enum class RminSchedule { kLinear, kTopFirst, kBinary };

/// One constrained solve (at least r_min objects in minimal time).
struct ConstrainedPlan {
  bool has_plan = false;    // false: infeasible, or a capped solve without an incumbent
  std::vector<int> route;   // viewpoints in visit order
  double time_s = 0.0;      // mission time of `route`, seconds
  std::string status;       // the solver's status ("optimal", "time_limit", "infeasible")
  long long nodes = 0;      // branch-and-bound nodes of this solve
};
using ConstrainedSolve = std::function<Result<ConstrainedPlan>(int r_min)>;

struct IterativeResult {
  std::vector<int> route;  // the returned plan (empty: stop)
  double time_s = 0.0;
  int r_min = 0;           // R_min of the returned plan (0: stop)
  std::vector<int> r_min_tried;  // R_min of every solve, in call order
  long long nodes = 0;     // summed over the solves
  bool any_time_limit = false;  // a solve hit its cap (its incumbent is judged by its own time)
};

/// Runs Alg. 1 for `num_objects` candidates within `t_max_s` seconds. A capped solve counts as
/// fitting when its incumbent's time is <= t_max_s. Errors: those of `solve`.
Result<IterativeResult> RunAlgorithm1(int num_objects, double t_max_s, RminSchedule schedule,
                                      const ConstrainedSolve& solve);

}  // namespace perceptbench::p09
