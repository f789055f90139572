// Task family "p09_milp_search" (paper p09, time-limited object search as a constrained
// deterministic MDP, MILP.7 and Alg. 1; issue 23). Seeded worlds (datasets/search_worlds) planned by
// registered SearchPlanners (methods/api/search_planner.h); every row is checked against the exact DP
// over the same DMDP (methods/p09_milp_search/exact_plans.h).
//
// Trials: for each n in `objects`, m in `viewpoints`, world k < worlds_per_config (seed
// StreamSeed(seed, "n=<n>/m=<m>/world=<k>", "search_world")) and each R_min (modes solve_time,
// policies, formulations; `r_min`, default 1..n) or each t_max fraction of the all-object tour T*(n)
// (mode iterative): one row per method.
//
// Experiment keys (besides the common ones):
//   mode: solve_time | policies | formulations | iterative
//   world: {rooms_x, rooms_y, num_obstacles, min_object_spacing_m, speed_m_s, recognition_s, ...}
//   objects: [6, 7]   viewpoints: [1, 2, 3]   worlds_per_config: 10   r_min: [..]   t_max_fractions: [..]
//   save_lp: false (CPLEX-LP model artifacts)   maps: false (route maps, p09 Fig. 3)
//   methods: [{name, label, params}]   search planners; the solve cap is each method's time_limit_s
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP09MilpSearch(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
