// The p04_clusters family (Fig. 14): clusters of each condition hold what the condition says, both methods give a
// row per frame, and spec errors name their position before any work.
#include "experiments/families/p04_edgelets/p04_clusters.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

constexpr const char* kP04ClustersSpec = R"(id: tiny_p04_clusters
title: tiny
task: p04_clusters
paper: {citation: none}
seed: 14
objects: [stapler, parts_box]
distractors: [box, can]
training:
  views: {kind: hemisphere, count: 4, radius_m: 0.85}
images: {width: 320, height: 240}
clusters: {conditions: [isolated, occluded, touching], per_condition: 2, occluded_visible: [0.3, 0.8], attempts: 60}
depth_regions: {foreground_m: 0.003}
methods:
  - {name: p04_edgelets, label: edgelets, params: {eps: 0.0628}}
  - {name: pcl_vfh_nn, label: vfh, params: {metric: histogram_intersection}}
)";

class P04ClustersTest : public FamilyRunTest {
 protected:
  P04ClustersTest() : FamilyRunTest("p04_clusters") {}
};

TEST_F(P04ClustersTest, ClustersHoldWhatTheirConditionSays) {
  auto outcome = RunExperiment(Write(kP04ClustersSpec), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "run" / "tiny_p04_clusters").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 12u);  // 3 conditions x 2 frames x 2 methods
  for (const reports::ResultRow& r : report->rows) {
    ASSERT_EQ(r.status, reports::RowStatus::kOk) << r.trial_id << ": " << r.message;
    const std::string condition = r.labels.at("condition");
    const double objects = r.values.at("cluster_objects");
    if (condition == "isolated") EXPECT_EQ(objects, 1) << r.trial_id;
    if (condition != "isolated") EXPECT_GE(objects, 2) << r.trial_id;
    if (condition == "occluded") EXPECT_LE(r.values.at("visible_fraction"), 0.8 + 0.05) << r.trial_id;
    if (condition == "touching") EXPECT_GE(r.values.at("visible_fraction"), 0.9 - 0.05) << r.trial_id;
    EXPECT_GT(r.values.at("cluster_points"), 100) << r.trial_id;
    if (r.method == "vfh") {
      const double mismatch = r.values.at("mismatch");
      EXPECT_GE(mismatch, 0);
      EXPECT_LE(mismatch, 1);  // histogram intersection mismatch
      EXPECT_EQ(r.values.at("pose_found"), 1);
    }
  }
}

TEST_F(P04ClustersTest, SpecErrorsNameTheirPositionBeforeAnyWork) {
  ExpectBadEditsFailBeforeWork(
      kP04ClustersSpec, "tiny_p04_clusters",
      {{"conditions: [isolated, occluded, touching]", "conditions: [isolated, hidden]", "spec.yaml:11:",
        "unknown condition 'hidden'"},
       {"occluded_visible: [0.3, 0.8]", "occluded_visible: [0.8, 0.3]", "spec.yaml:11:", "0 <= min < max <= 1"},
       {"foreground_m: 0.003", "foreground_m: -1", "spec.yaml:12:", "foreground_m"},
       {"distractors: [box, can]", "distractors: []", "spec.yaml:6:", "need distractors"},
       {"  - {name: pcl_vfh_nn, label: vfh, params: {metric: histogram_intersection}}",
        "  - {name: opencv_template_matching}", "spec.yaml:15:", "one p04_edgelets detector and one classifier"},
       {"params: {eps: 0.0628}", "params: {eps: 0}", "spec.yaml:14:", "eps"}});
}

}  // namespace
}  // namespace perceptbench::experiments
