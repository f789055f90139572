// The p05_normals family end to end on a tiny rendered tour with exact depth: every method's normals
// on planar pixels are near the truth, the integral image's labels match the true labels on most
// pixels, edges are worse than planes, the Fig. 3 table lists every method; bad input (an unknown
// kind, a FALS window RgbdNormals rejects) fails before any work at file:line:col.
#include "experiments/families/p05_manhattan/p05_normals.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// Line 11 is the FALS method (where the bad-input cases expect errors). Planar pixels here are those
// whose every method's neighbourhood lies on one plane: the kd-tree's 10 cm ball spans 13 px at 1 m
// (fx = 131 px at 160 x 120). At the integral window's 6 px (the family's default) the ball reaches
// across creases from "planar" pixels nearer than 2.2 m, and the kd-tree's error there is 1.3 deg,
// a property of the method that fig3 reports, not an error of its normals.
constexpr const char* kNormalsSpec = R"(id: tiny_p05_normals
title: tiny
task: p05_normals
paper: {citation: none}
seed: 3
sequences:
  - {name: tour, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 2, frames: 9}
camera: {width: 160, height: 120}
normal_methods:
  - {name: integral, kind: integral}
  - {name: fals, kind: fals, params: {window_px: 5}}
  - {name: kdtree, kind: kdtree, params: {radius_m: 0.1}}
noise: {model: none}
classes: {planar_radius_px: 13}
)";

class P05NormalsTest : public FamilyRunTest {
 protected:
  P05NormalsTest() : FamilyRunTest("pb_p05_normals") {}
};

TEST_F(P05NormalsTest, ExactDepthGivesTrueNormalsOnPlanes) {
  auto outcome = RunExperiment(Write(kNormalsSpec), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  const fs::path exp = dir_ / "run" / "tiny_p05_normals";
  auto report = reports::ReadExperimentDir(exp.string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 3u);
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.values.at("frames"), 3.0);
    const double planar = row.values.at("pixels.planar");
    ASSERT_GT(planar, 1000.0);
    const double planar_error = row.values.at("error_sum_deg.planar") / row.values.at("estimated.planar");
    const double edge_error = row.values.at("error_sum_deg.edge") / row.values.at("estimated.edge");
    // Exact depth: on planes every method is within a degree of the truth; near creases and depth
    // edges its window mixes surfaces.
    EXPECT_LT(planar_error, 1.0) << row.method;
    EXPECT_GT(edge_error, planar_error) << row.method;
    EXPECT_GT(row.values.at("within.planar") / planar, 0.9) << row.method;
    if (row.method != "integral") continue;
    // On planar pixels the labels of near-exact normals are the true labels.
    const double true_positive = row.values.at("label_true_positive.planar");
    EXPECT_GT(true_positive / row.values.at("label_truth.planar"), 0.9) << "recall";
    EXPECT_GT(true_positive / row.values.at("label_predicted.planar"), 0.95) << "precision";
  }
  const std::string csv = ReadFile((exp / "tables" / "fig3.csv").string()).value();
  for (const char* m : {"\nintegral,", "\nfals,", "\nkdtree,"}) EXPECT_NE(csv.find(m), std::string::npos) << csv;
}

TEST_F(P05NormalsTest, BadInputFailsBeforeWorkNamingTheKey) {
  ExpectBadEditsFailBeforeWork(kNormalsSpec, "tiny_p05_normals", {
      {"kind: fals, params: {window_px: 5}", "kind: sobel", "spec.yaml:11:", "expected integral, kdtree or fals"},
      {"window_px: 5", "window_px: 4", "spec.yaml:11:", "window_px"},
      {"{name: fals,", "{name: integral,", "spec.yaml:11:", "duplicate method 'integral'"},
  });
}

}  // namespace
}  // namespace perceptbench::experiments
