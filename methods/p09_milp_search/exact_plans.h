// Exact and heuristic plans without a solver: the DP reference over the DMDP, the greedy
// nearest-viewpoint baseline and the exhaustive test oracle.
#pragma once

#include <vector>

#include "methods/api/search_planner.h"
#include "methods/p09_milp_search/dmdp.h"

namespace perceptbench::p09 {

/// Earliest arrival at every DMDP state (forward DP in topological order; p09 note Sec. 2.7: with the
/// identified set in the state, MILP.7 is a shortest path in a DAG to the states with >= r_min
/// objects). Linear in the model size.
struct DpTable {
  std::vector<double> arrival_s;  // per state: minimal time from s0, seconds (inf: unreachable)
  std::vector<int> via_action;    // per state: the action reaching it on that path (-1 for s0)
  /// best_time_s[k] = T*(k) = minimal mission time of a plan identifying at least k objects
  /// (k = 0 .. n; k = 0 is the stop plan, 0 s); inf when no plan reaches k objects.
  std::vector<double> best_time_s;
  std::vector<int> best_state;  // per k: the state whose stop realises best_time_s[k] (-1 if none)
};
DpTable SolveDp(const Dmdp& dmdp, int num_objects);

/// The route (viewpoints) of the DP's best plan with at least `r_min` objects; empty if none.
std::vector<int> DpRoute(const Dmdp& dmdp, const DpTable& table, int r_min);

/// Largest k with FitsTimeLimit(T*(k), t_max_s) (0 when even one object does not fit).
int DpMaxObjectsWithin(const DpTable& table, double t_max_s);

/// Greedy baseline (p09 Sec. I, "best next viewpoint"): from the current location go to the nearest
/// viewpoint (travel time; ties: lowest index) of an unidentified object whose observation and the
/// return to the start still fit t_max_s (FitsTimeLimit); stop when none fits. Never exceeds t_max_s
/// beyond FitsTimeLimit's rounding tolerance.
std::vector<int> GreedyRoute(const SearchProblem& problem, double t_max_s);

/// Exhaustive oracle: minimal mission time over every ordered choice of >= r_min objects and one
/// viewpoint each (inf when none). For tests; REQUIRES problem.num_objects <= 5 (checked).
double ExhaustiveBestTime(const SearchProblem& problem, int r_min);

}  // namespace perceptbench::p09
