// protocol.sweep / protocol.folds (experiments/protocols/): key-path validation, variant expansion
// and trial ids, folds on the classification family (each instance held out exactly once), the
// combined report (suffixed metrics, per-fold table, metric-vs-value curves with the paper's points)
// and the rejection of folds by a family that does not support them.
#include "experiments/protocols/protocol.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// Two categories, 3 instances each, 2 test views: small enough to render in a second.
constexpr const char* kBase = R"(id: tiny_protocol
title: tiny
task: classification
paper:
  citation: none
  published:
    - {quantity: "accuracy at sigma 0", value: 1.0, metric: "accuracy/pcl_vfh_nn@sigma_mm=0"}
    - {quantity: "accuracy at sigma 30", value: 0.5, metric: "accuracy/pcl_vfh_nn@sigma_mm=30"}
seed: 5
dataset: {kind: procedural, categories: [ball, torus], instances_per_category: 3}
train_views: {kind: icosahedron_vertices, level: 0, radius_m: 0.8}
test_views: {kind: yaw_ring, count: 2, elevation_deg: 20, radius_m: 0.8}
camera: {width: 160, height: 120}
noise: {model: gaussian, sigma_mm: 0.0}
methods:
  - {name: pcl_vfh_nn}
)";

class ProtocolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_protocol_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  Result<std::unique_ptr<PlannedExperiment>> Plan(const std::string& text) {
    PB_ASSIGN_OR_RETURN(ExperimentSpec spec, LoadExperimentSpec(Write(text), RunSize::kFull));
    PB_ASSIGN_OR_RETURN(auto plan, families_.Plan(spec));
    PB_RETURN_IF_ERROR(spec.root.CheckAllKeysUsed());
    return plan;
  }
  std::string PlanError(const std::string& text) {
    auto plan = Plan(text);
    return plan.ok() ? std::string("(planned)") : plan.status().message();
  }
  RunOptions Options(const std::string& out) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 2;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }

  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(ProtocolTest, SweepAndFoldsExpandIntoPrefixedTrials) {
  auto plan = Plan(std::string(kBase) +
                   "protocol: {folds: 3, sweep: {key: noise.sigma_mm, name: sigma_mm, values: [0, 30]}}\n");
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const auto& ids = (*plan)->TrialIds();
  // 2 sigma x 3 folds x (2 categories x 1 held-out instance x 2 views).
  ASSERT_EQ(ids.size(), 2u * 3u * 4u);
  EXPECT_EQ(ids.front(), "sigma_mm=0/fold=0/model=ball_00/view=000");
  EXPECT_EQ(ids.back(), "sigma_mm=30/fold=2/model=torus_02/view=001");
  // k-fold: every instance is held out exactly once per sweep value.
  std::map<std::string, int> held_out;
  for (const auto& id : ids) {
    if (id.rfind("sigma_mm=0/", 0) != 0) continue;
    const auto model = id.substr(id.find("model="), id.find("/view") - id.find("model="));
    held_out[model]++;
  }
  ASSERT_EQ(held_out.size(), 6u);
  for (const auto& [model, views] : held_out) EXPECT_EQ(views, 2) << model;
}

TEST_F(ProtocolTest, RejectsBadProtocolsWithTheKey) {
  EXPECT_NE(PlanError(std::string(kBase) + "protocol: {sweep: {key: noise.sigma, values: [1, 2]}}\n").find("key 'sigma' does not exist"),
            std::string::npos);
  EXPECT_NE(PlanError(std::string(kBase) + "protocol: {sweep: {key: seed, values: [1, 2]}}\n").find("sweep a family key"),
            std::string::npos);
  EXPECT_NE(PlanError(std::string(kBase) + "protocol: {sweep: {key: noise.sigma_mm, values: [1, 1]}}\n").find("listed twice"),
            std::string::npos);
  EXPECT_NE(PlanError(std::string(kBase) + "protocol: {sweep: {key: 'noise..x', values: [1]}}\n").find("not a key path"),
            std::string::npos);
  EXPECT_NE(PlanError(std::string(kBase) + "protocol: {folds: 1}\n").find("protocol.folds"), std::string::npos);
  EXPECT_NE(PlanError(std::string(kBase) + "protocol: {folds: 4}\n").find("must be at least protocol.folds"), std::string::npos);
  // A swept value the family rejects names the variant.
  EXPECT_NE(PlanError(std::string(kBase) + "protocol: {sweep: {key: noise.model, values: [none, laser]}}\n").find("model=laser"),
            std::string::npos);
  // An unknown key inside a variant is still an unknown key.
  EXPECT_NE(PlanError(std::string(kBase) + "bogus: 1\nprotocol: {folds: 3}\n").find("bogus: unknown key"), std::string::npos);
}

TEST_F(ProtocolTest, FamilyWithoutFoldsRejectsThem) {
  const std::string spec = R"(id: tiny_render
title: tiny
task: render_check
paper: {citation: none}
dataset: {kind: procedural, categories: [box], instances_per_category: 1}
views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
camera: {width: 64, height: 48}
protocol: {folds: 2}
)";
  EXPECT_NE(PlanError(spec).find("does not support protocol.folds"), std::string::npos) << PlanError(spec);
}

TEST_F(ProtocolTest, ReportPoolsFoldsAndDrawsTheSweepCurve) {
  auto outcome = RunExperiment(
      Write(std::string(kBase) + "protocol: {folds: 3, sweep: {key: noise.sigma_mm, name: sigma_mm, values: [0, 30]}}\n"),
      families_, Options("out"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_protocol").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  ASSERT_TRUE(metrics.count("accuracy/pcl_vfh_nn@sigma_mm=0"));
  ASSERT_TRUE(metrics.count("accuracy/pcl_vfh_nn@sigma_mm=30"));
  ASSERT_TRUE(metrics.count("accuracy/pcl_vfh_nn/fold_sd@sigma_mm=0"));
  // A ball and a torus are told apart without noise; 30 mm of depth noise on a 0.8 m view destroys
  // the surface normals VFH is built from.
  EXPECT_GE(metrics.at("accuracy/pcl_vfh_nn@sigma_mm=0"), 0.75);
  EXPECT_LT(metrics.at("accuracy/pcl_vfh_nn@sigma_mm=30"), metrics.at("accuracy/pcl_vfh_nn@sigma_mm=0"));
  // Pooled confusion matrix per sigma: all 12 held-out tests of the three folds.
  int matrices = 0;
  for (const auto& cm : report->confusion_matrices) {
    double total = 0;
    for (const auto& row : cm.counts) for (double c : row) total += c;
    EXPECT_EQ(total, 12.0) << cm.id;
    ++matrices;
  }
  EXPECT_EQ(matrices, 2);
  std::set<std::string> tables;
  for (const auto& t : report->tables) tables.insert(t.id);
  EXPECT_TRUE(tables.count("folds_sigma_mm_0"));
  EXPECT_TRUE(tables.count("sweep_sigma_mm"));
  // The accuracy curve: ours at x = 0, 30 and the paper's points dashed.
  const reports::LineChartFigure* chart = nullptr;
  for (const auto& c : report->line_charts) {
    if (c.id == "sweep_accuracy_vs_sigma_mm") chart = &c;
  }
  ASSERT_NE(chart, nullptr);
  ASSERT_EQ(chart->series.size(), 1u);
  EXPECT_EQ(chart->series[0].x, (std::vector<double>{0.0, 30.0}));
  ASSERT_EQ(chart->published.size(), 1u);
  EXPECT_EQ(chart->published[0].y, (std::vector<double>{1.0, 0.5}));
  // Rows carry the variant as columns.
  ASSERT_FALSE(report->rows.empty());
  EXPECT_EQ(report->rows.front().labels.at("fold"), "0");
  EXPECT_EQ(report->rows.front().labels.at("sweep.sigma_mm"), "0");
}

}  // namespace
}  // namespace perceptbench::experiments
