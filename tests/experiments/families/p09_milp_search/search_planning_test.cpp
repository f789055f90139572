// The p09_milp_search family end to end on tiny seeded worlds: MILP.7 (GLPK) rows at the DP's optimum
// with exactly R_min objects, Alg. 1 and greedy within t_max and never above the DP's object count,
// and rows that do not depend on the thread count.
#include "experiments/families/p09_milp_search/search_planning.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "experiments/families/p09_milp_search/search_family.h"
#include "experiments/runner/runner.h"
#include "methods/p09_milp_search/iterative.h"
#include "reports/csv_writer.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kP09SolveTimeSpec = R"(id: tiny_search
title: tiny
task: p09_milp_search
paper: {citation: none}
seed: 9
mode: solve_time
objects: [4]
viewpoints: [1, 2]
worlds_per_config: 2
methods:
  - {name: p09_milp7_glpk, params: {time_limit_s: 30}}
  - {name: p09_dp}
)";

constexpr const char* kP09IterativeSpec = R"(id: tiny_search
title: tiny
task: p09_milp_search
paper: {citation: none}
seed: 9
mode: iterative
objects: [4]
viewpoints: [1]
worlds_per_config: 2
t_max_fractions: [0.3, 0.7, 1.0]
methods:
  - {name: p09_iterative, label: alg1_binary, params: {schedule: binary, time_limit_s: 30}}
  - {name: p09_greedy}
  - {name: p09_dp, params: {budget: t_max}}
)";

class P09SearchPlanningTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p09_search_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string WriteSpec(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  Result<reports::ExperimentReport> Run(const std::string& text, const std::string& out, int threads = 1) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = threads;
    o.progress = Progress::Mode::kQuiet;
    auto outcome = RunExperiment(WriteSpec(text), families_, o);
    if (!outcome.ok()) return outcome.status();
    EXPECT_EQ(outcome->failed_rows, 0u);
    return reports::ReadExperimentDir((dir_ / out / "tiny_search").string());
  }

  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(P09SearchPlanningTest, Milp7RowsAreTheDpOptimumWithExactlyRMinObjects) {
  auto report = Run(kP09SolveTimeSpec, "solve");
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 32u);  // 2 m x 2 worlds x R_min 1..4 x 2 methods
  for (const auto& row : report->rows) {
    const double r_min = row.values.at("r_min");
    EXPECT_EQ(row.labels.at("solve_status"), "optimal") << row.trial_id << " " << row.method;
    EXPECT_EQ(row.values.at("objects"), r_min) << row.trial_id << " " << row.method;
    const double dp = row.values.at("dp_time_s");
    EXPECT_GT(dp, 0.0) << row.trial_id;
    EXPECT_NEAR(row.values.at("mission_time_s"), dp, 1e-6 * dp) << row.trial_id << " " << row.method;
    EXPECT_FALSE(row.labels.at("route").empty()) << row.trial_id << " " << row.method;
  }
}

TEST_F(P09SearchPlanningTest, MissionPlannersStayWithinTmaxAndTheDpObjectCount) {
  auto report = Run(kP09IterativeSpec, "iterative");
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 18u);  // 2 worlds x 3 t_max fractions x 3 methods
  int alg1_below_dp = 0;
  for (const auto& row : report->rows) {
    const double t_max = row.values.at("t_max_s");
    EXPECT_GT(t_max, 0.0) << row.trial_id;
    EXPECT_TRUE(::perceptbench::p09::FitsTimeLimit(row.values.at("mission_time_s"), t_max))
        << row.trial_id << " " << row.method;
    EXPECT_LE(row.values.at("objects"), row.values.at("dp_objects")) << row.trial_id << " " << row.method;
    if (row.method == "p09_dp") EXPECT_EQ(row.values.at("objects"), row.values.at("dp_objects")) << row.trial_id;
    if (row.method == "alg1_binary" && row.values.at("objects") < row.values.at("dp_objects")) ++alg1_below_dp;
  }
  // Alg. 1 over exact solves finds the DP's count, also at t_max = T*(n) where its plan ties with the DP's.
  EXPECT_EQ(alg1_below_dp, 0);
}

TEST_F(P09SearchPlanningTest, RowsDoNotDependOnThreads) {
  auto one = Run(kP09SolveTimeSpec, "one", 1);
  auto two = Run(kP09SolveTimeSpec, "two", 2);
  ASSERT_TRUE(one.ok() && two.ok());
  EXPECT_EQ(reports::FormatResultsCsv(one->rows, /*include_timings=*/false).value(),
            reports::FormatResultsCsv(two->rows, /*include_timings=*/false).value());
}

TEST(P09SolverOutcome, TimeLimitWithoutIncumbentLeavesThePlanColumnsEmptyAndSaysSo) {
  const auto& f = p09::Rows();
  SearchSolverStats s;
  s.solve_status = "time_limit";
  s.has_incumbent = false;
  s.nodes = 120;
  reports::ResultRow row;
  EXPECT_FALSE(p09::RecordSolverOutcome(s, &row));
  EXPECT_EQ(f.time_limit.Get(row), 1.0);
  EXPECT_EQ(f.nodes.Get(row), 120.0);
  EXPECT_FALSE(f.gap.Get(row).has_value());
  EXPECT_FALSE(f.objects.Get(row).has_value());
  EXPECT_FALSE(f.mission_time_s.Get(row).has_value());
  EXPECT_FALSE(f.optimum_error_s.Get(row).has_value());
  EXPECT_NE(row.message.find("without an incumbent"), std::string::npos) << row.message;
}

TEST(P09SolverOutcome, TimeLimitWithIncumbentKeepsItsGap) {
  const auto& f = p09::Rows();
  SearchSolverStats s;
  s.solve_status = "time_limit";
  s.gap = 0.25;
  reports::ResultRow row;
  EXPECT_TRUE(p09::RecordSolverOutcome(s, &row));
  EXPECT_EQ(f.time_limit.Get(row), 1.0);
  EXPECT_EQ(f.gap.Get(row), 0.25);
  EXPECT_TRUE(row.message.empty());
}

}  // namespace
}  // namespace perceptbench::experiments
