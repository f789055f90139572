// The p07_shelf family (experiments/families/p07_odufinder/p07_shelf.h) end to end on a tiny
// catalogue: the target alone is fully visible and carries keypoints, a board over half its width
// hides part of it, a neighbour is counted in view, the two compared methods get one claim per
// condition other than "alone"; a compare label that names no method fails at its position.
#include "experiments/families/p07_odufinder/p07_shelf.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

constexpr const char* kP07ShelfSpec = R"(id: tiny_p07_shelf
title: tiny
task: p07_shelf
paper: {citation: none}
seed: 5
camera: {width: 320, height: 240}
catalogue: {products: {categories: [box], instances_per_category: 3}}
methods:
  - {name: p07_odufinder, label: fused, params: {s_cluster: 10, tree: {branching: 4, depth: 3}}}
  - {name: p07_odufinder, label: single, params: {scoring: single_document, tree: {branching: 4, depth: 3}}}
shelf: {targets: 3, distance_min_m: 0.5, distance_max_m: 0.6}
conditions:
  - {name: alone}
  - {name: pair, neighbours: 1}
  - {name: half_hidden, occlusion: 0.5}
compare: {fused: fused, single: single}
)";

class P07ShelfTest : public FamilyRunTest {
 protected:
  P07ShelfTest() : FamilyRunTest("pb_p07_shelf") {}
};

TEST_F(P07ShelfTest, BoardHidesTheTargetAndNeighboursAreInView) {
  auto outcome = RunExperiment(Write(kP07ShelfSpec), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "run" / "tiny_p07_shelf").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 6u) << "3 targets x 2 methods";
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.values.at("visible.alone"), 1.0);
    EXPECT_EQ(row.values.at("in_view.alone"), 1.0);
    EXPECT_GT(row.values.at("target_keypoints.alone"), 0.0) << row.trial_id;
    EXPECT_LT(row.values.at("visible.half_hidden"), 0.9) << row.trial_id;
    EXPECT_GT(row.values.at("visible.half_hidden"), 0.1) << row.trial_id;
    EXPECT_EQ(row.values.at("in_view.pair"), 2.0) << row.trial_id << ": the neighbour stands 1 cm beside it";
    EXPECT_GE(row.values.at("distance_m"), 0.5);
    EXPECT_LE(row.values.at("distance_m"), 0.6);
  }
  ASSERT_EQ(report->claims.size(), 2u);
  EXPECT_EQ(report->claims[0].id, "fusion_beats_single_pair");
  EXPECT_EQ(report->claims[1].id, "fusion_beats_single_half_hidden");
}

TEST_F(P07ShelfTest, PurityAndVisibleBinsCountEveryView) {
  std::string text = std::string(kP07ShelfSpec) +
                     "cluster_purity: true\nvisible_fraction_bins: [[0.0, 0.5], [0.5, 0.9], [0.9, 1.0]]\n";
  auto outcome = RunExperiment(Write(text), *families_, Options("beyond"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto report = reports::ReadExperimentDir((dir_ / "beyond" / "tiny_p07_shelf").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  for (const auto& row : report->rows) {
    const bool fused = row.method == "fused";
    EXPECT_EQ(row.values.count("clustered_keypoints.pair"), fused ? 1u : 0u) << row.method << ": clusters only when grown";
    if (!fused) continue;
    for (const char* c : {"alone", "pair", "half_hidden"}) {
      const std::string k = c;
      EXPECT_LE(row.values.at("majority_keypoints." + k), row.values.at("clustered_keypoints." + k));
      EXPECT_LE(row.values.at("covered_products." + k), row.values.at("in_view." + k));
      EXPECT_LE(row.values.at("merged_clusters." + k), row.values.at("clusters." + k));
    }
  }
  const reports::Table* bins = nullptr;
  for (const auto& t : report->tables) {
    if (t.id == "top1_by_visible") bins = &t;
  }
  ASSERT_NE(bins, nullptr);
  ASSERT_EQ(bins->rows.size(), 3u * 2u) << "3 bins x 2 methods";
  int views = 0;
  for (const auto& r : bins->rows) views += r[1] == "fused" ? std::stoi(r[2]) : 0;
  EXPECT_EQ(views, 3 * 3) << "every condition's view of every target falls in one bin";
}

TEST_F(P07ShelfTest, CameraEffectsAndLowResolutionConditions) {
  std::string text = kP07ShelfSpec;
  const std::string from = "  - {name: half_hidden, occlusion: 0.5}\n";
  text.replace(text.find(from), from.size(),
               "  - {name: half_res, resolution_scale: 0.5}\n"
               "  - {name: dim_jpeg, camera_effects: {exposure_ev: -1.3, jpeg_quality: 30}}\n");
  auto outcome = RunExperiment(Write(text), *families_, Options("photo"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "photo" / "tiny_p07_shelf").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.values.at("visible.half_res"), 1.0) << "the mask is the rendered one";
    EXPECT_LT(row.values.at("keypoints.half_res"), row.values.at("keypoints.alone")) << row.trial_id;
    EXPECT_NE(row.values.at("keypoints.dim_jpeg"), row.values.at("keypoints.alone")) << row.trial_id;
  }
}

TEST_F(P07ShelfTest, CameraEffectsErrorsNameTheirPosition) {
  std::string text = kP07ShelfSpec;
  const std::string from = "  - {name: half_hidden, occlusion: 0.5}\n";
  text.replace(text.find(from), from.size(), "  - {name: bad, camera_effects: {jpeg_quality: 500}}\n");
  auto outcome = RunExperiment(Write(text), *families_, Options("bad_effects"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find("spec.yaml:15:"), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("jpeg_quality"), std::string::npos) << outcome.status().message();
}

TEST_F(P07ShelfTest, VisibleBinsMustAscend) {
  std::string text = std::string(kP07ShelfSpec) + "visible_fraction_bins: [[0.5, 1.0], [0.0, 0.5]]\n";
  auto outcome = RunExperiment(Write(text), *families_, Options("bad_bins"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find("spec.yaml:17:"), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("ascending"), std::string::npos) << outcome.status().message();
}

TEST_F(P07ShelfTest, CompareLabelMustNameAMethod) {
  std::string text = kP07ShelfSpec;
  const std::string from = "single: single}";
  text.replace(text.find(from), from.size(), "single: plain}");
  auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find("spec.yaml:16:"), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("no method labelled 'plain'"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::experiments
