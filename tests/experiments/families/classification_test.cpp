// The classification family end to end on a tiny configuration: real renders, the real
// pcl_vfh_nn baseline, real report files. Checks the outcome on easy classes, failure rows for
// bad methods, and that results do not depend on threads or sharding (timing columns aside).
#include "experiments/families/classification.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "reports/csv_writer.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSpec = R"(id: tiny_classification
title: tiny
task: classification
paper: {citation: none}
seed: 3
dataset: {kind: procedural, categories: [ball, torus, mug], instances_per_category: 2, train_instances: 1}
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 0.8}
test_views: {kind: yaw_ring, count: 3, elevation_deg: 20, radius_m: 0.8}
camera: {width: 320, height: 240}
noise: {model: kinect}
methods:
  - {name: pcl_vfh_nn, params: {metric: chi_square}}
)";

class ClassificationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_classification_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  RunOptions Options(const std::string& out, int threads = 1) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = threads;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  std::string RowsWithoutTimings(const std::string& out) {
    auto report = reports::ReadExperimentDir((dir_ / out / "tiny_classification").string());
    EXPECT_TRUE(report.ok()) << report.status().message();
    return reports::FormatResultsCsv(report->rows, /*include_timings=*/false).value();
  }

  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(ClassificationTest, VfhBaselineSeparatesEasyClassesAndReportsConfusion) {
  auto outcome = RunExperiment(Write(kSpec), families_, Options("one"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 9u);  // 3 categories x 1 held-out instance x 3 views
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "one" / "tiny_classification").string());
  ASSERT_TRUE(report.ok());
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  // Chance is 1/3; a ball, a torus and a mug are far apart in VFH space even with Kinect noise.
  EXPECT_GE(metrics.at("accuracy/pcl_vfh_nn"), 0.66);
  EXPECT_GE(metrics.at("top2_accuracy/pcl_vfh_nn"), metrics.at("accuracy/pcl_vfh_nn"));
  ASSERT_EQ(report->confusion_matrices.size(), 1u);
  double total = 0;
  for (const auto& row : report->confusion_matrices[0].counts) {
    for (double c : row) total += c;
  }
  EXPECT_EQ(total, 9.0);
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.labels.at("model").substr(0, row.labels.at("truth").size()), row.labels.at("truth"));
    EXPECT_TRUE(row.labels.at("model").find("_01") != std::string::npos) << "tested a training instance";
  }
}

TEST_F(ClassificationTest, ResultsDoNotDependOnThreadsOrShards) {
  const std::string spec = Write(kSpec);
  ASSERT_TRUE(RunExperiment(spec, families_, Options("one", 1)).ok());
  ASSERT_TRUE(RunExperiment(spec, families_, Options("two", 2)).ok());
  EXPECT_EQ(RowsWithoutTimings("one"), RowsWithoutTimings("two"));
  for (int i = 0; i < 2; ++i) {
    RunOptions o = Options("shards", 2);
    o.shard = {i, 2};
    ASSERT_TRUE(RunExperiment(spec, families_, o).ok());
  }
  ASSERT_TRUE(MergeShards({(dir_ / "shards").string()}, families_, (dir_ / "merged").string(), "").ok());
  EXPECT_EQ(RowsWithoutTimings("one"), RowsWithoutTimings("merged"));
}

TEST_F(ClassificationTest, RenderCacheIsReusedAndGivesIdenticalResults) {
  const std::string spec = Write(kSpec);
  RunOptions first = Options("cold");
  first.cache_dir = (dir_ / "cache").string();
  RunOptions second = Options("warm");
  second.cache_dir = first.cache_dir;
  ASSERT_TRUE(RunExperiment(spec, families_, first).ok());
  ASSERT_TRUE(RunExperiment(spec, families_, second).ok());
  EXPECT_EQ(RowsWithoutTimings("cold"), RowsWithoutTimings("warm"));
  auto cold = reports::ReadExperimentDir((dir_ / "cold" / "tiny_classification").string());
  auto warm = reports::ReadExperimentDir((dir_ / "warm" / "tiny_classification").string());
  ASSERT_TRUE(cold.ok() && warm.ok());
  const auto& cold_cache = (*cold->provenance)["run"]["render_cache"];
  const auto& warm_cache = (*warm->provenance)["run"]["render_cache"];
  // Every render of the first run is a miss,
  // every render of the second a hit.
  EXPECT_EQ(cold_cache["hits"].get<int>(), 0);
  EXPECT_GT(cold_cache["misses"].get<int>(), 0);
  EXPECT_EQ(warm_cache["hits"].get<int>(), cold_cache["misses"].get<int>());
  EXPECT_EQ(warm_cache["misses"].get<int>(), 0);
}

TEST_F(ClassificationTest, UnknownMethodAndBadParamsAreRejectedBeforeWork) {
  std::string text = kSpec;
  text.replace(text.find("{name: pcl_vfh_nn"), 17, "{name: cvfh_nope");
  auto unknown = RunExperiment(Write(text), families_, Options("bad"));
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("spec.yaml:12:5: methods[0]: unknown classification method"),
            std::string::npos)
      << unknown.status().message();
  EXPECT_NE(unknown.status().message().find("pcl_vfh_nn"), std::string::npos) << "valid names listed";

  text = kSpec;
  text.replace(text.find("metric: chi_square"), 18, "metric: l7");
  auto bad_param = RunExperiment(Write(text), families_, Options("bad"));
  ASSERT_FALSE(bad_param.ok());
  EXPECT_NE(bad_param.status().message().find("metric: unknown value \"l7\""), std::string::npos)
      << bad_param.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(ClassificationTest, UnknownNoiseModelListsTheValidOnes) {
  std::string text = kSpec;
  text.replace(text.find("{model: kinect}"), 15, "{model: speckle}");
  auto bad = RunExperiment(Write(text), families_, Options("bad"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("spec.yaml:10:"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("expected none, kinect or gaussian, got 'speckle'"), std::string::npos)
      << bad.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

}  // namespace
}  // namespace perceptbench::experiments
