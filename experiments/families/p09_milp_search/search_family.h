// Internals of the "p09_milp_search" family (search_planning.h): params, row schema, report.
#pragma once

#include <string>
#include <vector>

#include "datasets/search_worlds/search_world.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/api/search_planner.h"

namespace perceptbench {
struct Registries;
}

namespace perceptbench::experiments::p09 {

/// What the experiment file measures (one file per mode, issue 23 experiments 1-4).
enum class SearchMode { kSolveTime, kPolicies, kFormulations, kIterative };

struct SearchFamilyParams {
  SearchMode mode = SearchMode::kSolveTime;
  search_worlds::SearchWorldParams world;  // num_objects / viewpoints_per_object set per configuration
  std::vector<int> objects{6, 7};          // n values (p09 Sec. V: 6 and 7 candidate objects)
  std::vector<int> viewpoints{1, 2, 3};    // m values (the paper: "different number of viewpoints")
  int worlds_per_config = 10;              // K worlds per (n, m) (issue 23)
  std::vector<int> r_min;                  // empty: 1 .. n (values above n give infeasible rows)
  std::vector<double> t_max_fractions;     // iterative: t_max as fractions of T*(n), the all-object tour
  bool save_lp = false;  // each MILP / LP planner's model as a CPLEX-LP artifact of the trial
  bool maps = false;     // each row's route drawn on the world map (PNG artifact; p09 Fig. 3)
  std::vector<MethodSpec> methods;
};

/// Reads and validates the family's keys; every method is created once. Errors name file:line:col.
Status ReadSearchParams(const ExperimentSpec& spec, const Registries& registries, SearchFamilyParams* p);

struct SearchRows {
  SearchRows();
  kit::RowSchema schema;
  kit::LabelField method_name, config, group, world_seed, solve_status, route, map, lp_file;
  kit::ValueField n, m, r_min, t_max_fraction, t_max_s, objects, mission_time_s, dp_time_s, dp_objects,
      optimum_error_s, matches_dp, nodes, gap, root_gap, variables, binaries, model_rows, solver_calls,
      stochastic_states, time_limit, infeasible, exact_r_min;
  kit::TimingField plan, solve, dp;
  kit::KeyedField<kit::TimingField> stage;
};
const SearchRows& Rows();

/// Records the solver outcome of a plan on `row` (status, time_limit / infeasible flags, nodes, model
/// size, and the gap when there is an incumbent) and returns whether the row carries a plan. No plan:
/// "infeasible", or a capped solve ("time_limit") without an incumbent; such a row leaves objects,
/// route, mission time, gap and the optimum error empty and its message says so.
bool RecordSolverOutcome(const SearchSolverStats& stats, reports::ResultRow* row);

/// The report per mode: tables, charts, maps and claims.
Status AggregateSearchRows(const std::vector<reports::ResultRow>& rows, const SearchFamilyParams& p,
                           const std::vector<std::string>& groups, reports::ExperimentReport* report);

/// The route of `plan_route` on `world` as a PNG (objects coloured, circles per viewpoint, the start
/// as a black square, the route as straight segments between the visited locations).
std::string DrawSearchMap(const search_worlds::SearchWorld& world, const std::vector<int>& route);

}  // namespace perceptbench::experiments::p09
