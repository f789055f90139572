// p09 Alg. 1: the last plan within t_max, "stop" when none fits, the three schedules agree.
#include "methods/p09_milp_search/iterative.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "methods/p09_milp_search/exact_plans.h"
#include "methods/p09_milp_search/p09_planners.h"
#include "methods/register_builtin.h"
#include "tests/methods/p09_milp_search/p09_test_problems.h"

namespace perceptbench::p09 {
namespace {

// The constrained solve of Alg. 1 answered by the DP (exact), so schedules can be compared fast.
ConstrainedSolve DpSolve(const SearchProblem& problem, const Dmdp& dmdp, const DpTable& table) {
  return [&problem, &dmdp, &table](int r_min) -> Result<ConstrainedPlan> {
    ConstrainedPlan plan;
    plan.status = "infeasible";
    if (r_min <= problem.num_objects && std::isfinite(table.best_time_s[r_min])) {
      plan.has_plan = true;
      plan.status = "optimal";
      plan.route = DpRoute(dmdp, table, r_min);
      plan.time_s = table.best_time_s[r_min];
    }
    return plan;
  };
}

TEST(P09IterativeTest, ReturnsTheLastPlanWithinTmaxUnderEverySchedule) {
  for (int i = 0; i < 20; ++i) {
    const SearchProblem problem = testing::RandomSearchProblem(900 + i, 3 + i % 5, 1 + i % 3);
    Result<Dmdp> dmdp = BuildDmdp(problem);
    ASSERT_TRUE(dmdp.ok());
    const DpTable table = SolveDp(*dmdp, problem.num_objects);
    const int n = problem.num_objects;
    for (double fraction : {0.1, 0.35, 0.6, 0.9, 1.1}) {
      const double t_max = fraction * table.best_time_s[n];
      const int expected = DpMaxObjectsWithin(table, t_max);
      for (RminSchedule schedule : {RminSchedule::kLinear, RminSchedule::kTopFirst, RminSchedule::kBinary}) {
        Result<IterativeResult> run = RunAlgorithm1(n, t_max, schedule, DpSolve(problem, *dmdp, table));
        ASSERT_TRUE(run.ok());
        EXPECT_EQ(run->r_min, expected) << "schedule " << static_cast<int>(schedule);
        EXPECT_TRUE(FitsTimeLimit(run->time_s, t_max));
        EXPECT_EQ(static_cast<int>(run->route.size()), expected);
        if (schedule == RminSchedule::kBinary) {
          EXPECT_LE(static_cast<int>(run->r_min_tried.size()), static_cast<int>(std::ceil(std::log2(n + 1))));
        }
        if (schedule == RminSchedule::kLinear) {
          EXPECT_EQ(static_cast<int>(run->r_min_tried.size()), std::min(expected + 1, n));
        }
        if (schedule == RminSchedule::kTopFirst && expected == n) {
          EXPECT_EQ(run->r_min_tried.size(), 1u);
        }
      }
    }
  }
}

// Two objects, one viewpoint each, t_rec = 0; travel start - a 0.1 s, a - b 0.2 s, b - start 0.3 s.
// Both orders take 0.6 s, but summed in visit order a, b gives 0.1 + 0.2 + 0.3 = 0.6000000000000001
// and b, a gives 0.3 + 0.2 + 0.1 = 0.6 (binary rounding), the DP's T*(2).
SearchProblem TiedOrdersProblem() {
  SearchProblem p;
  p.num_objects = 2;
  p.viewpoint_object = {0, 1};
  p.travel_s = {0.0, 0.1, 0.3,  //
                0.1, 0.0, 0.2,  //
                0.3, 0.2, 0.0};
  p.recognition_s = 0.0;
  return p;
}

TEST(P09IterativeTest, APlanWhoseTimeEqualsTmaxUpToRoundingFits) {
  const SearchProblem problem = TiedOrdersProblem();
  const std::vector<int> ab{0, 1}, ba{1, 0};
  ASSERT_GT(RouteTime(problem, ab), RouteTime(problem, ba));  // the premise: the sums differ in the last bit
  Result<Dmdp> dmdp = BuildDmdp(problem);
  ASSERT_TRUE(dmdp.ok());
  const DpTable table = SolveDp(*dmdp, 2);
  const double t_max = table.best_time_s[2];  // t_max = T*(n), as iterative.yaml's fraction 1.0
  ASSERT_EQ(DpMaxObjectsWithin(table, t_max), 2);
  // The MILP cannot tell the two optimal orders apart; this solve returns a, b.
  const ConstrainedSolve solve = [&problem, &ab](int r_min) -> Result<ConstrainedPlan> {
    ConstrainedPlan plan;
    plan.has_plan = r_min <= 2;
    plan.status = plan.has_plan ? "optimal" : "infeasible";
    if (plan.has_plan) plan.route = r_min == 1 ? std::vector<int>{0} : ab;
    plan.time_s = RouteTime(problem, plan.route);
    return plan;
  };
  for (RminSchedule schedule : {RminSchedule::kLinear, RminSchedule::kTopFirst, RminSchedule::kBinary}) {
    Result<IterativeResult> run = RunAlgorithm1(2, t_max, schedule, solve);
    ASSERT_TRUE(run.ok());
    EXPECT_EQ(run->r_min, 2) << "schedule " << static_cast<int>(schedule);
    EXPECT_EQ(run->route, ab) << "schedule " << static_cast<int>(schedule);
    EXPECT_TRUE(FitsTimeLimit(run->time_s, t_max));
  }
  // The greedy baseline goes a (nearest), then b: the same tie, the same verdict.
  EXPECT_EQ(GreedyRoute(problem, t_max), ab);
  // A real excess is refused: 1 ms over 0.6 s.
  EXPECT_FALSE(FitsTimeLimit(0.601, 0.6));
  EXPECT_EQ(GreedyRoute(problem, 0.599), std::vector<int>{0});
}

TEST(P09IterativeTest, StopsWhenNotEvenOneObjectFits) {
  const SearchProblem problem = testing::RandomSearchProblem(4, 4, 2);
  Result<Dmdp> dmdp = BuildDmdp(problem);
  ASSERT_TRUE(dmdp.ok());
  const DpTable table = SolveDp(*dmdp, 4);
  Result<IterativeResult> run = RunAlgorithm1(4, 0.5 * table.best_time_s[1], RminSchedule::kLinear,
                                              DpSolve(problem, *dmdp, table));
  ASSERT_TRUE(run.ok());
  EXPECT_TRUE(run->route.empty());
  EXPECT_EQ(run->r_min, 0);
  EXPECT_EQ(run->r_min_tried, std::vector<int>{1});
}

TEST(P09IterativeTest, RegisteredPlannerWithCbcAndGlpkMatchesTheDpUnderEachSchedule) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  SearchProblem problem = testing::RandomSearchProblem(31, 5, 2);
  Result<Dmdp> dmdp = BuildDmdp(problem);
  ASSERT_TRUE(dmdp.ok());
  const DpTable table = SolveDp(*dmdp, 5);
  for (double fraction : {0.7, 1.0}) {  // 1.0: t_max = T*(n), the solver's plan ties with the DP's
    problem.t_max_s = fraction * table.best_time_s[5];
    const int expected = DpMaxObjectsWithin(table, problem.t_max_s);
    for (const char* schedule : {"linear", "top_first", "binary"}) {
      for (const char* solver : {"cbc", "glpk"}) {
        nlohmann::json params;
        params["schedule"] = schedule;
        params["solver"] = solver;
        auto planner = registries.search_planners.Create("p09_iterative", params);
        ASSERT_TRUE(planner.ok()) << planner.status().message();
        const SearchPlan plan = planner.value()->Plan(problem);
        ASSERT_TRUE(plan.status.ok()) << plan.status.message();
        EXPECT_EQ(static_cast<int>(plan.route.size()), expected) << fraction << " " << schedule << " " << solver;
        EXPECT_NEAR(plan.time_s, table.best_time_s[expected], 1e-6 * table.best_time_s[expected]);
        EXPECT_TRUE(FitsTimeLimit(plan.time_s, problem.t_max_s));
      }
    }
  }
}

}  // namespace
}  // namespace perceptbench::p09
