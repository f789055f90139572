// The p07_retrieval family's roi_extrinsic_error (experiments/families/p07_odufinder/p07_kitchen.cpp) end
// to end on a tiny kitchen: with no error the ROIs are the clusters' own pixels and overlap their objects'
// visible boxes well; a large rotation error moves them off; an error out of range fails at its position.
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

}  // namespace
}  // namespace perceptbench::experiments
