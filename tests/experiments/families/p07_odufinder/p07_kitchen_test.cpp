// The p07_retrieval family (experiments/families/p07_odufinder/p07_kitchen.cpp) end to end on a tiny
// kitchen. roi_extrinsic_error: with no error the ROIs are the clusters' own pixels and overlap their
// objects' visible boxes well; a large rotation error moves them off; an error out of range fails at its
// position. Learning from the flagged views (Table III, the paper's protocol): the crops the plain method
// flagged become documents, so the learned copy names them when re-tested; a bad source names its line.
#include <gtest/gtest.h>

#include <string>

#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

constexpr const char* kKitchenSpec = R"(id: tiny_p07_kitchen
title: tiny
task: p07_retrieval
paper: {citation: none}
seed: 7
dataset: {kind: product_textures, categories: [box, can], instances_per_category: 2}
database_views: {kind: yaw_ring, count: 2, elevation_deg: 10, radius_m: 0.6}
camera: {width: 320, height: 240}
scenes:
  - {name: scene_1, objects: [box_00, can_00, box_01], cameras: 3}
roi_extrinsic_error: {rotation_deg: ROTATION, translation_m: 0}
methods:
  - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 4, depth: 3}}}
)";

class P07KitchenTest : public FamilyRunTest {
 protected:
  P07KitchenTest() : FamilyRunTest("pb_p07_kitchen") {}
  std::string Spec(const std::string& rotation) {
    std::string text = kKitchenSpec;
    text.replace(text.find("ROTATION"), 8, rotation);
    return text;
  }
  double RoiIou(const std::string& rotation, const std::string& run) {
    auto outcome = RunExperiment(Write(Spec(rotation)), *families_, Options(run));
    EXPECT_TRUE(outcome.ok()) << outcome.status().message();
    if (!outcome.ok()) return -1;
    EXPECT_EQ(outcome->failed_rows, 0u);
    auto report = reports::ReadExperimentDir((dir_ / run / "tiny_p07_kitchen").string());
    EXPECT_TRUE(report.ok()) << report.status().message();
    if (!report.ok()) return -1;
    for (const auto& m : report->metrics) {
      if (m.name == "roi_iou_mean") return m.value;
    }
    ADD_FAILURE() << "no roi_iou_mean";
    return -1;
  }
};

TEST_F(P07KitchenTest, RoiIouFallsWithTheExtrinsicRotationError) {
  const double exact = RoiIou("0", "exact");
  const double off = RoiIou("8", "off");
  EXPECT_GT(exact, 0.6) << "a cluster's pixels cover most of its object's visible box (the Kinect loses edges)";
  EXPECT_LT(off, exact - 0.2) << "8 degrees move a box up to ~37 px (f = 262.5 px at 320 x 240)";
}

TEST_F(P07KitchenTest, ExtrinsicErrorOutOfRangeFailsAtItsPosition) {
  auto outcome = RunExperiment(Write(Spec("90")), *families_, Options("bad"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find("spec.yaml:11:"), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("rotation_deg"), std::string::npos) << outcome.status().message();
}

constexpr const char* kLearningSpec = R"(id: tiny_p07_learning
title: tiny
task: p07_retrieval
paper: {citation: none}
seed: 7
dataset: {kind: product_textures, categories: [box, can], instances_per_category: 2}
unknown_objects: {categories: [box], instances_per_category: 1, seed: 1001}
database_views: {kind: yaw_ring, count: 2, elevation_deg: 10, radius_m: 0.6}
camera: {width: 320, height: 240}
scenes:
  - {name: scene_1, objects: [box_00, unknown_box_00], cameras: 3}
learn: {methods: [odufinder], sources: SOURCES, views: {count: 2}}
methods:
  - {name: p07_odufinder, label: odufinder, params: {tree: {branching: 4, depth: 3}, include_full_doc: true}}
)";

double Metric(const reports::ExperimentReport& report, const std::string& name) {
  for (const auto& m : report.metrics) {
    if (m.name == name) return m.value;
  }
  ADD_FAILURE() << "no metric " << name;
  return -1;
}

TEST_F(P07KitchenTest, LearningTheFlaggedViewsNamesThemWhenRetested) {
  std::string text = kLearningSpec;
  text.replace(text.find("SOURCES"), 7, "[flagged_views, in_hand]");
  auto outcome = RunExperiment(Write(text), *families_, Options("learn"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "learn" / "tiny_p07_learning").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  const double flagged = Metric(*report, "unknown_recall/odufinder");
  EXPECT_GT(flagged, 0.0) << "the plain method flags some ROI of the unknown box";
  // Each flagged crop is learnt, and its own whole-ROI document answers it at L1 distance 0 (vote 2 >
  // 0.5); a crop named wrongly before is not learnt.
  EXPECT_GE(Metric(*report, "learnt_recall/odufinder_learned_flagged"), flagged);
  double learnt_rois = 0;
  for (const auto& row : report->rows) {
    if (row.method == "odufinder_learned" || row.method == "odufinder_learned_flagged") learnt_rois += row.values.at("learnt_rois");
    if (row.method == "odufinder") EXPECT_EQ(row.values.count("learnt_rois"), 0u) << "only learned copies count them";
  }
  EXPECT_GT(learnt_rois, 0.0) << "the learned copies see the learnt object's ROIs";
}

TEST_F(P07KitchenTest, UnknownLearningSourceFailsAtItsPosition) {
  std::string text = kLearningSpec;
  text.replace(text.find("SOURCES"), 7, "[flagged_views, from_the_web]");
  auto outcome = RunExperiment(Write(text), *families_, Options("bad_source"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find("spec.yaml:12:"), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("from_the_web"), std::string::npos) << outcome.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
