// MILP.7 (CBC, GLPK), [13]'s MILP and LP.2 + Eq. 4 against the DP reference and the exhaustive
// oracle; Theorem 1 (x is one simple path); CPLEX-LP files re-read by GLPK.
#include "methods/p09_milp_search/formulations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "methods/p09_milp_search/exact_plans.h"
#include "methods/p09_milp_search/iterative.h"
#include "methods/p09_milp_search/lp_solvers.h"
#include "tests/methods/p09_milp_search/p09_test_problems.h"
#include "tests/support/test_support.h"

namespace perceptbench::p09 {
namespace {

// Optima compared to 1e-6 relative (the "DP checks every MILP optimum (1e-6)").
bool SameOptimum(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); }

struct SmallWorld {
  SearchProblem problem;
  int r_min;
};

// 50 small worlds: n = 2..5 objects, m = 1..3 viewpoints, r_min = 1..n.
std::vector<SmallWorld> FiftySmallWorlds() {
  std::vector<SmallWorld> worlds;
  for (int i = 0; i < 50; ++i) {
    const int n = 2 + i % 4, m = 1 + (i / 4) % 3;
    worlds.push_back({testing::RandomSearchProblem(1000 + i, n, m), 1 + (i * 7) % n});
  }
  return worlds;
}

TEST(P09FormulationsTest, Milp7OptimaOfCbcAndGlpkEqualTheDpAndTheOracleAndXIsOnePath) {
  for (const SmallWorld& w : FiftySmallWorlds()) {
    Result<Dmdp> dmdp = BuildDmdp(w.problem);
    ASSERT_TRUE(dmdp.ok());
    const DpTable table = SolveDp(*dmdp, w.problem.num_objects);
    const double dp_time = table.best_time_s[w.r_min];
    EXPECT_TRUE(SameOptimum(dp_time, ExhaustiveBestTime(w.problem, w.r_min)));
    EXPECT_TRUE(SameOptimum(RouteTime(w.problem, DpRoute(*dmdp, table, w.r_min)), dp_time));
    const LinearModel model = BuildMilp7(*dmdp, w.r_min);
    for (MilpSolver solver : {MilpSolver::kCbc, MilpSolver::kGlpk}) {
      Result<SolveResult> solved = SolveModel(model, solver, SolveOptions{});
      ASSERT_TRUE(solved.ok()) << solved.status().message();
      ASSERT_EQ(solved->status, "optimal");
      EXPECT_TRUE(SameOptimum(-solved->objective, dp_time)) << SolverVersion(solver) << ": " << -solved->objective
                                                            << " s vs DP " << dp_time << " s";
      const FollowedPath path = FollowPath(*dmdp, solved->x);
      EXPECT_TRUE(path.single_path) << SolverVersion(solver);
      EXPECT_GE(static_cast<int>(path.route.size()), w.r_min);
      EXPECT_TRUE(SameOptimum(RouteTime(w.problem, path.route), dp_time));
    }
  }
}

TEST(P09FormulationsTest, Milp13GivesTheSameOptimumWithTwiceTheColumns) {
  const std::vector<SmallWorld> worlds = FiftySmallWorlds();
  for (size_t i = 0; i < worlds.size(); i += 3) {
    Result<Dmdp> dmdp = BuildDmdp(worlds[i].problem);
    ASSERT_TRUE(dmdp.ok());
    const LinearModel milp13 = BuildMilp13(*dmdp, worlds[i].r_min, 1.0);
    EXPECT_EQ(milp13.num_columns(), 2 * dmdp->num_actions());
    EXPECT_EQ(milp13.num_rows(), 2 * dmdp->num_states + 1 + dmdp->num_actions());
    Result<SolveResult> solved = SolveModel(milp13, MilpSolver::kCbc, SolveOptions{});
    ASSERT_TRUE(solved.ok() && solved->status == "optimal");
    const double dp_time = SolveDp(*dmdp, worlds[i].problem.num_objects).best_time_s[worlds[i].r_min];
    EXPECT_TRUE(SameOptimum(-solved->objective, dp_time));
  }
}

TEST(P09FormulationsTest, RminAboveTheObjectCountIsInfeasible) {
  const SearchProblem problem = testing::RandomSearchProblem(5, 3, 2);
  Result<Dmdp> dmdp = BuildDmdp(problem);
  ASSERT_TRUE(dmdp.ok());
  for (MilpSolver solver : {MilpSolver::kCbc, MilpSolver::kGlpk}) {
    Result<SolveResult> solved = SolveModel(BuildMilp7(*dmdp, 4), solver, SolveOptions{});
    ASSERT_TRUE(solved.ok());
    EXPECT_EQ(solved->status, "infeasible") << SolverVersion(solver);
  }
}

// Start at 0, object A at 1 m, objects B and C together at 10 m on a line (1 m/s, t_rec = 0):
// T(>= 1) = 2 s (A), T(>= 2) = T(>= 3) = 20 s. With r_min = 2 the LP mixes 1/2 of "A, stop" and 1/2
// of "A, B, C, stop" (1 + 3 objects over 2 = 2), 11 s, stochastic in state (A, {A}).
SearchProblem MixingInstance() {
  const std::vector<double> pos{0.0, 1.0, 10.0, 10.0};
  SearchProblem p;
  p.num_objects = 3;
  p.viewpoint_object = {0, 1, 2};
  for (double a : pos) {
    for (double b : pos) p.travel_s.push_back(std::abs(a - b));
  }
  p.recognition_s = 0.0;
  return p;
}

TEST(P09FormulationsTest, Lp2Eq4MixesTwoPathsOnAHandBuiltInstance) {
  Result<Dmdp> dmdp = BuildDmdp(MixingInstance());
  ASSERT_TRUE(dmdp.ok());
  SolveOptions relax;
  relax.relax = true;
  Result<SolveResult> lp = SolveModel(BuildLp2Eq4(*dmdp, 2), MilpSolver::kGlpk, relax);
  ASSERT_TRUE(lp.ok() && lp->status == "optimal");
  EXPECT_NEAR(lp->objective, -11.0, 1e-9);
  EXPECT_GE(CountStochasticStates(*dmdp, lp->x), 1);
  EXPECT_FALSE(FollowPath(*dmdp, lp->x).single_path);
  Result<SolveResult> milp = SolveModel(BuildMilp7(*dmdp, 2), MilpSolver::kCbc, SolveOptions{});
  ASSERT_TRUE(milp.ok());
  EXPECT_NEAR(milp->objective, -20.0, 1e-9);
  EXPECT_EQ(CountStochasticStates(*dmdp, milp->x), 0);
}

TEST(P09FormulationsTest, CplexLpFileReReadByGlpkGivesTheSameOptimum) {
  const std::filesystem::path dir = test_support::FreshTempDir("p09_lp_files");
  for (int i = 0; i < 6; ++i) {
    const SearchProblem problem = testing::RandomSearchProblem(77 + i, 4, 2);
    Result<Dmdp> dmdp = BuildDmdp(problem);
    ASSERT_TRUE(dmdp.ok());
    const int r_min = 1 + i % 4;
    const LinearModel model = BuildMilp7(*dmdp, r_min);
    const std::string path = (dir / ("milp7_" + std::to_string(i) + ".lp")).string();
    ASSERT_TRUE(WriteCplexLp(model, path).ok());
    Result<SolveResult> reread = SolveCplexLpWithGlpk(path, SolveOptions{});
    ASSERT_TRUE(reread.ok()) << reread.status().message();
    ASSERT_EQ(reread->status, "optimal");
    EXPECT_TRUE(SameOptimum(-reread->objective, SolveDp(*dmdp, 4).best_time_s[r_min]));
  }
  EXPECT_EQ(SolveCplexLpWithGlpk((dir / "missing.lp").string(), SolveOptions{}).status().code(), StatusCode::kIoError);
}

TEST(P09FormulationsTest, GreedyNeverExceedsTmaxAndNeverBeatsTheDp) {
  for (int i = 0; i < 50; ++i) {
    const SearchProblem problem = testing::RandomSearchProblem(500 + i, 2 + i % 5, 1 + i % 3);
    Result<Dmdp> dmdp = BuildDmdp(problem);
    ASSERT_TRUE(dmdp.ok());
    const DpTable table = SolveDp(*dmdp, problem.num_objects);
    const double all = table.best_time_s[problem.num_objects];
    for (double fraction : {0.05, 0.2, 0.5, 0.8, 1.0, 1.2}) {
      const double t_max = fraction * all;
      const std::vector<int> route = GreedyRoute(problem, t_max);
      EXPECT_TRUE(FitsTimeLimit(RouteTime(problem, route), t_max)) << RouteTime(problem, route) << " > " << t_max;
      EXPECT_LE(static_cast<int>(route.size()), DpMaxObjectsWithin(table, t_max));
    }
  }
}

}  // namespace
}  // namespace perceptbench::p09
