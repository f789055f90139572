// The p03 family: planning (trial ids, sweep prefixes, bad keys) and a tiny run end to end. Its fold
// statistics and merged-class accuracy are tested with the evaluators (classification_metrics_test).
#include "experiments/families/p03_lidar_templates/p03_lidar_family.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_root.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kP03Spec = R"(id: tiny_p03
title: tiny
task: p03_lidar_classification
paper: {citation: none}
seed: 2
field:
  class_counts: {car: 4, pole: 4, building: 4}
cad:
  templates: {car: {models: 1, views: 2}, pole: {models: 1, views: 1}, building: {models: 1, views: 2}}
evaluation: {training: TRAINING, folds: 2}
methods:
  - {name: pcl_vfh_nn, label: vfh, params: {voxel_leaf_m: 0.1, normal_radius_m: 0.35}}
tables:
  - {kind: confusion, id: table_x, method: vfh}
  - {kind: template_counts, id: counts, paper: {car: 2, pole: 1, building: 2}}
  - {kind: class_counts, id: field_counts, paper: {car: 4, pole: 4, building: 4}}
)";

class P03FamilyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p03_family_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(std::string text, const std::string& training, const std::string& extra = "") {
    text.replace(text.find("TRAINING"), 8, training);
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text + extra).ok());
    return path;
  }
  Result<std::unique_ptr<PlannedExperiment>> Plan(const std::string& path) {
    PB_ASSIGN_OR_RETURN(auto spec, LoadExperimentSpec(path, RunSize::kFull));
    return families_.Plan(spec);
  }
  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(P03FamilyTest, PlansOneTrialPerSegmentWithFoldsInTheIds) {
  auto plan = Plan(Write(kP03Spec, "field"));
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const auto& ids = (*plan)->TrialIds();
  ASSERT_EQ(ids.size(), 12u);
  EXPECT_EQ(ids[0].rfind("fold=0/segment=", 0), 0u) << ids[0];
  EXPECT_EQ(ids.back().rfind("fold=1/segment=", 0), 0u) << ids.back();
  int fold0 = 0;
  for (const auto& id : ids) fold0 += id.rfind("fold=0/", 0) == 0;
  EXPECT_EQ(fold0, 6);  // stratified: 2 of each class per fold
}

TEST_F(P03FamilyTest, SweepPrefixesTheTrainingConditionAndRealCloudsAddTrials) {
  auto plan = Plan(Write(kP03Spec, "cad",
                         "sweep: {gap: [0, 1], components: [density]}\nreal_clouds: [{name: car6, label: car}]\n"));
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const auto& ids = (*plan)->TrialIds();
  ASSERT_EQ(ids.size(), 3 * 12u + 1);  // field reference + 2 gaps, + the real cloud
  EXPECT_EQ(ids[0].rfind("train=field/fold=0/", 0), 0u) << ids[0];
  EXPECT_EQ(ids[12].rfind("train=cad_gap0.00/fold=0/", 0), 0u) << ids[12];
  EXPECT_EQ(ids.back(), "real=car6");
}

TEST_F(P03FamilyTest, RejectsBadKeys) {
  EXPECT_FALSE(Plan(Write(kP03Spec, "web")).ok());
  auto bad_class = Plan(Write(kP03Spec, "field", "real_clouds: [{name: car6, label: tractor}]\n"));
  ASSERT_FALSE(bad_class.ok());
  EXPECT_NE(bad_class.status().message().find("unknown class"), std::string::npos) << bad_class.status().message();
  std::string unknown_method = kP03Spec;
  unknown_method.replace(unknown_method.find("label: vfh"), 10, "label: zzz");
  EXPECT_FALSE(Plan(Write(unknown_method, "field")).ok());  // the confusion table names 'vfh'
}

TEST_F(P03FamilyTest, RowsHoldOnlyTheDeclaredFields) {
  auto plan = Plan(Write(kP03Spec, "cad", "real_clouds: [{name: car6, label: car}]\n"));
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const kit::RowSchema* schema = (*plan)->RowFields();
  ASSERT_NE(schema, nullptr);
  WorkerContext context(0);
  // A field segment and the real cloud (classified, or skipped when the PCL test data is absent).
  for (size_t trial : {size_t{0}, (*plan)->TrialIds().size() - 1}) {
    const auto rows = (*plan)->RunTrial(trial, context);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_TRUE(schema->CheckRow(rows[0]).ok()) << schema->CheckRow(rows[0]).message();
    EXPECT_EQ(rows[0].labels.at("train"), "cad");
    EXPECT_EQ(rows[0].labels.count("predicted"), 1u);
    if (rows[0].status == reports::RowStatus::kOk) EXPECT_TRUE(rows[0].timings_ms.count("classify"));
  }
}

TEST_F(P03FamilyTest, CadTrainedRunEndToEnd) {
  RunOptions o;
  o.out_root = (dir_ / "out").string();
  o.threads = 2;
  o.progress = Progress::Mode::kQuiet;
  auto outcome = RunExperiment(Write(kP03Spec, "cad"), families_, o);
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 12u);
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_p03").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  ASSERT_TRUE(metrics.count("accuracy/vfh"));
  EXPECT_GE(metrics.at("merged_accuracy/vfh"), metrics.at("pooled_accuracy/vfh"));
  std::map<std::string, reports::Table> tables;
  for (const auto& t : report->tables) tables[t.id] = t;
  ASSERT_TRUE(tables.count("counts"));
  EXPECT_EQ(tables["counts"].rows.back()[3], "5");  // 2 + 1 + 2 templates trained on
  ASSERT_TRUE(tables.count("field_counts"));
  EXPECT_EQ(tables["field_counts"].rows.back()[tables["field_counts"].columns.size() - 3], "12");
  ASSERT_TRUE(tables.count("table_x"));
  EXPECT_EQ(tables["table_x"].rows.size(), 8u);  // 7 classes + accuracy
}

TEST_F(P03FamilyTest, ClassifiesTheRealOutdoorClouds) {
  for (const char* f : {"pcl/car6.pcd", "pcl/lamppost.pcd"}) {
    auto path = FindDataPath(f);
    if (!path.ok()) GTEST_SKIP() << "real data absent: " << f << ": " << path.status().message();
  }
  RunOptions o;
  o.out_root = (dir_ / "real").string();
  o.progress = Progress::Mode::kQuiet;
  auto outcome = RunExperiment(
      Write(kP03Spec, "cad", "real_clouds: [{name: car6, label: car}, {name: lamppost, label: pole}]\n"), families_, o);
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 14u);
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "real" / "tiny_p03").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  const reports::Table* real = nullptr;
  for (const auto& t : report->tables) {
    if (t.id == "real_clouds") real = &t;
  }
  ASSERT_NE(real, nullptr);
  ASSERT_EQ(real->rows.size(), 2u);
  for (const auto& row : real->rows) {
    EXPECT_NE(row[2], "") << row[0];                      // points were loaded
    const std::string predicted = row[4];                 // the one method's label
    EXPECT_TRUE(predicted == "car" || predicted == "pole" || predicted == "building") << row[0] << ": " << predicted;
  }
}

}  // namespace
}  // namespace perceptbench::experiments
