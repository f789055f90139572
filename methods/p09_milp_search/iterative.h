// p09 Alg. 1 (iterative MILP, Sec. VI): solve the constrained problem for a sequence of R_min
// values and return the plan with the most objects whose mission time fits t_max.
// The printed loop returns the plan that broke the limit; we return the last plan within t_max, and
// "stop" (the empty plan) when already R_min = 1 does not fit (p09 note Sec. 2.8).
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::p09 {

/// Relative tolerance of the time-limit test (not in the paper; a harness choice). Criterion: two
/// routes of equal real time, summed in different orders (a route and its reverse; the MILP cannot
/// tell them apart), differ by rounding only, ~1e-16 per addition, < 1e-13 relative for the <= 25
/// legs and the few hundred grid steps of a travel time; two grid travel times that really differ
/// (integer numbers of 0.1 m and 0.1 sqrt(2) m steps; |p + q sqrt(2)| >= ~1 / (3 q)) differ by
/// ~1e-7 relative or more for the routes of issue 23's worlds (<= ~3000 diagonal steps, <= ~300 s).
/// 1e-9 lies between the two.
inline constexpr double kTimeLimitRelTolerance = 1e-9;

/// Whether a plan of mission time `time_s` fits the limit `t_max_s` (Alg. 1's test "time > t_max"
/// negated), seconds: time_s <= t_max_s up to kTimeLimitRelTolerance, so a plan whose time equals
/// t_max up to rounding fits. Used by Alg. 1, the DP's count within t_max and the greedy baseline.
inline bool FitsTimeLimit(double time_s, double t_max_s) {
  return time_s <= t_max_s + kTimeLimitRelTolerance * std::abs(t_max_s);
}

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
