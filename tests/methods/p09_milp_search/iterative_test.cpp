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
        EXPECT_LE(run->time_s, t_max);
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

TEST(P09IterativeTest, RegisteredPlannerWithCbcMatchesTheDpUnderEachSchedule) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  SearchProblem problem = testing::RandomSearchProblem(31, 5, 2);
  Result<Dmdp> dmdp = BuildDmdp(problem);
  ASSERT_TRUE(dmdp.ok());
  const DpTable table = SolveDp(*dmdp, 5);
  problem.t_max_s = 0.7 * table.best_time_s[5];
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
      EXPECT_EQ(static_cast<int>(plan.route.size()), expected) << schedule << " " << solver;
      EXPECT_NEAR(plan.time_s, table.best_time_s[expected], 1e-6 * table.best_time_s[expected]);
      EXPECT_LE(plan.time_s, problem.t_max_s);
    }
  }
}

}  // namespace
}  // namespace perceptbench::p09
