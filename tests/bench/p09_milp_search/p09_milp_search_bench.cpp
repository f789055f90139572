// Issue 23 speed goals (one core; n = 7 objects, m = 5 viewpoints each): travel matrix (a grid
// shortest-path search per location) <= 100 ms, MILP.7 build <= 50 ms, DP <= 2 ms; binary-search Alg. 1 uses
// <= ceil(log2 n) + 1 solves (counter "solves"). MILP.7 solves per R_min give the MILP / DP factor.
#include <benchmark/benchmark.h>

#include <cmath>

#include "datasets/core/rng.h"
#include "datasets/search_worlds/search_world.h"
#include "experiments/families/p09_milp_search/search_problem.h"
#include "methods/p09_milp_search/dmdp.h"
#include "methods/p09_milp_search/exact_plans.h"
#include "methods/p09_milp_search/formulations.h"
#include "methods/p09_milp_search/iterative.h"
#include "methods/p09_milp_search/lp_solvers.h"

namespace perceptbench {
namespace {

search_worlds::SearchWorld World(int n, int m) {
  search_worlds::SearchWorldParams p;
  p.num_objects = n;
  p.viewpoints_per_object = m;
  return search_worlds::MakeSearchWorld(p, StreamSeed(9, "bench", "search_world")).value();
}

SearchProblem Problem(const search_worlds::SearchWorld& w) { return experiments::p09::ProblemOfWorld(w); }

void BM_TravelMatrix(benchmark::State& state) {
  const search_worlds::SearchWorld w = World(7, 5);
  std::vector<Eigen::Vector2d> points{w.start};
  points.insert(points.end(), w.viewpoints.begin(), w.viewpoints.end());
  for (auto _ : state) benchmark::DoNotOptimize(search_worlds::GridTravelTimes(w.grid, points, 0.5));
  state.counters["locations"] = static_cast<double>(points.size());
}
BENCHMARK(BM_TravelMatrix)->Unit(benchmark::kMillisecond);

void BM_Milp7Build(benchmark::State& state) {
  const SearchProblem problem = Problem(World(7, 5));
  for (auto _ : state) {
    const p09::Dmdp dmdp = p09::BuildDmdp(problem).value();
    benchmark::DoNotOptimize(p09::BuildMilp7(dmdp, 4));
  }
}
BENCHMARK(BM_Milp7Build)->Unit(benchmark::kMillisecond);

void BM_Dp(benchmark::State& state) {
  const SearchProblem problem = Problem(World(7, 5));
  const p09::Dmdp dmdp = p09::BuildDmdp(problem).value();
  for (auto _ : state) benchmark::DoNotOptimize(p09::SolveDp(dmdp, 7));
  state.counters["binaries"] = dmdp.num_actions();
}
BENCHMARK(BM_Dp)->Unit(benchmark::kMillisecond);

// MILP.7 on n = 6, m = state.range(1), R_min = state.range(0); solver by state.range(2) (0 CBC, 1 GLPK).
void BM_Milp7Solve(benchmark::State& state) {
  const SearchProblem problem = Problem(World(6, static_cast<int>(state.range(1))));
  const p09::Dmdp dmdp = p09::BuildDmdp(problem).value();
  const p09::LinearModel model = p09::BuildMilp7(dmdp, static_cast<int>(state.range(0)));
  p09::SolveOptions options;
  options.time_limit_s = 60;
  const p09::MilpSolver solver = state.range(2) == 0 ? p09::MilpSolver::kCbc : p09::MilpSolver::kGlpk;
  for (auto _ : state) benchmark::DoNotOptimize(p09::SolveModel(model, solver, options));
}
BENCHMARK(BM_Milp7Solve)
    ->ArgsProduct({{1, 2, 3, 4, 5, 6}, {1}, {0, 1}})
    ->ArgNames({"r_min", "m", "glpk"})
    ->Unit(benchmark::kMillisecond);

// Alg. 1 solve counts per schedule (the constrained solve answered by the DP; counts are what matter).
void BM_Algorithm1Solves(benchmark::State& state) {
  const SearchProblem problem = Problem(World(7, 5));
  const p09::Dmdp dmdp = p09::BuildDmdp(problem).value();
  const p09::DpTable table = p09::SolveDp(dmdp, 7);
  const auto schedule = static_cast<p09::RminSchedule>(state.range(0));
  const double t_max = 0.6 * table.best_time_s[7];
  const p09::ConstrainedSolve solve = [&](int r) -> Result<p09::ConstrainedPlan> {
    p09::ConstrainedPlan plan;
    plan.has_plan = r <= 7;
    plan.status = plan.has_plan ? "optimal" : "infeasible";
    if (plan.has_plan) plan.time_s = table.best_time_s[r];
    return plan;
  };
  size_t solves = 0;
  for (auto _ : state) solves = p09::RunAlgorithm1(7, t_max, schedule, solve)->r_min_tried.size();
  state.counters["solves"] = static_cast<double>(solves);
  state.counters["bound"] = std::ceil(std::log2(7.0)) + 1;
}
BENCHMARK(BM_Algorithm1Solves)->Arg(0)->Arg(1)->Arg(2)->ArgName("schedule");

}  // namespace
}  // namespace perceptbench

BENCHMARK_MAIN();
