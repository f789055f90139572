// The sanity family end to end on a tiny configuration: real OSMesa renders, real ray caster,
// real report files. Checks the outcome (GL depth agrees with analytic ray distances) and that
// results do not depend on threads or sharding (timing columns aside).
#include "experiments/families/render_check.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// results.csv without the time_ms.* columns (wall times differ run to run).
std::string WithoutTimings(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (header) {
      for (const auto& c : cells) keep.push_back(c.rfind("time_ms.", 0) != 0);
      header = false;
    }
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i < keep.size() && keep[i]) out += cells[i] + ",";
    }
    out += "\n";
  }
  return out;
}

class RenderCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_render_check_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    spec_ = (dir_ / "tiny.yaml").string();
    ASSERT_TRUE(WriteFileAtomic(spec_, R"(id: tiny_render_check
title: tiny
task: render_check
paper:
  citation: none
  published: [{quantity: agreement, value: 1.0, metric: depth_within_tolerance_min}]
seed: 5
dataset: {kind: procedural, categories: [box, mug, torus], instances_per_category: 1}
views: {kind: icosahedron_vertices, level: 0, radius_m: 0.8}
camera: {width: 64, height: 48}
tolerances: {depth_error_max_mm: 0.5}
)").ok());
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  RunOptions Options(const std::string& out, int threads = 1) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = threads;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  std::string Csv(const std::string& out) {
    return WithoutTimings(ReadFile((dir_ / out / "tiny_render_check" / "results.csv").string()).value());
  }

  fs::path dir_;
  std::string spec_;
  FamilyRegistry families_;
};

TEST_F(RenderCheckTest, GlDepthAgreesWithAnalyticRayCasting) {
  auto outcome = RunExperiment(spec_, families_, Options("one"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "one" / "tiny_render_check").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  EXPECT_GE(metrics.at("depth_within_tolerance_min"), 0.999);
  EXPECT_GE(metrics.at("pixel_agreement_min"), 0.99);
  EXPECT_GT(metrics.at("views_per_second"), 0.0);
  ASSERT_EQ(report->rows.size(), 3u);
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.values.at("views"), 12.0) << row.trial_id;  // level 0: icosahedron vertices
    EXPECT_LT(row.values.at("depth_error_mean_mm"), 0.05) << row.trial_id;
  }
  ASSERT_EQ(report->comparisons.size(), 1u);
  EXPECT_TRUE(report->comparisons[0].ours.has_value());
}

TEST_F(RenderCheckTest, ResultsDoNotDependOnThreadsOrShards) {
  ASSERT_TRUE(RunExperiment(spec_, families_, Options("one", 1)).ok());
  ASSERT_TRUE(RunExperiment(spec_, families_, Options("two", 2)).ok());
  EXPECT_EQ(Csv("one"), Csv("two"));
  for (int i = 0; i < 2; ++i) {
    RunOptions o = Options("shards");
    o.shard = {i, 2};
    ASSERT_TRUE(RunExperiment(spec_, families_, o).ok());
  }
  ASSERT_TRUE(MergeShards({(dir_ / "shards").string()}, families_, (dir_ / "merged").string(), "").ok());
  EXPECT_EQ(Csv("one"), Csv("merged"));
}

TEST_F(RenderCheckTest, UnknownCategoryIsRejectedWithItsLocation) {
  std::string text = ReadFile(spec_).value();
  text.replace(text.find("mug"), 3, "teapot");
  ASSERT_TRUE(WriteFileAtomic(spec_, text).ok());
  auto outcome = RunExperiment(spec_, families_, Options("bad"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.status().message().find("tiny.yaml:8:"), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("unknown category 'teapot'"), std::string::npos) << outcome.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
