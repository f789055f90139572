// The p05_manhattan family end to end on a tiny rendered tour with exact depth: every scorer finds
// the room's frame within T at the largest budget, MSAC and the variant within 1 degree, and the
// Fig. 8 table lists every budget; bad input (budgets not ascending, T <= 0, multiplier < 1, unknown scorer) fails before any
// work at file:line:col naming the key.
#include "experiments/families/p05_manhattan/p05_manhattan.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// Line 9 is `budgets`, line 10 `scorers`, line 11 `msac`, line 14 an added `clutter` (where the bad-input
// cases expect errors).
constexpr const char* kP05Spec = R"(id: tiny_p05
title: tiny
task: p05_manhattan
paper: {citation: none}
seed: 3
sequences:
  - {name: tour, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 2, frames: 9}
camera: {width: 160, height: 120}
budgets: [16, 64, 256]
scorers: [ransac, msac, variant]
msac: {threshold_deg: 5, outlier_multiplier: 10}
noise: {model: none}
seeds: 2
)";

class P05ManhattanTest : public FamilyRunTest {
 protected:
  P05ManhattanTest() : FamilyRunTest("pb_p05_manhattan") {}
};

TEST_F(P05ManhattanTest, ExactDepthFindsTheRoomFrameAtTheLargestBudget) {
  auto outcome = RunExperiment(Write(kP05Spec), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  const fs::path exp = dir_ / "run" / "tiny_p05";
  auto report = reports::ReadExperimentDir(exp.string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 3u);  // 1 sequence x 3 scorers
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.values.at("frames"), 3.0) << "poses 0, 4 and 8 of 9";
    EXPECT_EQ(row.values.at("samples"), 6.0) << "3 frames x 2 seeds";
    EXPECT_EQ(row.values.at("found@K00256"), 1.0);
    // Every scorer's best frame holds the room's pixels within T = 5 deg of its axes.
    EXPECT_LT(row.values.at("error_deg@K00256"), 5.0) << row.method;
    if (row.method == "ransac") continue;
    // Exact depth: only the integral-image normals' smoothing at edges separates the truth from the
    // best cost of MSAC and the variant; RANSAC's count is flat within T, so it is not held to this.
    EXPECT_LT(row.values.at("error_deg@K00256"), 1.0) << row.method;
    EXPECT_GE(row.values.at("share_within@K00256"), 0.9) << row.method;
  }
  const std::string csv = ReadFile((exp / "tables" / "fig8.csv").string()).value();
  for (const char* k : {"\n16,", "\n64,", "\n256,"}) EXPECT_NE(csv.find(k), std::string::npos) << csv;
}

// A quasi-Manhattan tour (cross walls 10 degrees off square) beside the Manhattan one: its estimates are
// scored against each view's dominant frame (floor + the wall direction with most pixels), so exact depth
// finds it within 1 degree as in a Manhattan room, and the report gives both kinds apart.
TEST_F(P05ManhattanTest, QuasiTourIsScoredAgainstEachViewsDominantFrame) {
  std::string text = kP05Spec;
  const std::string tour = "  - {name: tour, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false}, building_seed: 2, frames: 9}\n";
  text.replace(text.find(tour), tour.size(),
               tour + "  - {name: quasi, building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: false, "
                      "cross_wall_angle_deg: 80}, building_seed: 2, frames: 9}\n");
  auto outcome = RunExperiment(Write(text), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  const fs::path exp = dir_ / "run" / "tiny_p05";
  auto report = reports::ReadExperimentDir(exp.string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 6u);  // 2 sequences x 3 scorers
  int quasi_rows = 0;
  for (const auto& row : report->rows) {
    if (row.trial_id.find("quasi") == std::string::npos) {
      EXPECT_EQ(row.values.count("no_wall_frames"), 0u) << "a Manhattan tour needs no dominant frame";
      continue;
    }
    ++quasi_rows;
    ASSERT_EQ(row.values.count("no_wall_frames"), 1u);
    EXPECT_EQ(row.values.at("frames") + row.values.at("no_wall_frames"), 3.0);
    ASSERT_GT(row.values.at("frames"), 0.0);
    if (row.method == "ransac") continue;
    EXPECT_LT(row.values.at("error_deg@K00256"), 1.0) << row.method;
  }
  EXPECT_EQ(quasi_rows, 3);
  for (const char* t : {"fig8.csv", "fig8_manhattan.csv", "fig8_quasi.csv"}) {
    EXPECT_TRUE(fs::exists(exp / "tables" / t)) << t;
  }
  bool quasi_metric = false, manhattan_metric = false;
  for (const auto& m : report->metrics) {
    quasi_metric |= m.name == "mean_error_deg@K256/variant/quasi";
    manhattan_metric |= m.name == "mean_error_deg@K256/variant/manhattan";
  }
  EXPECT_TRUE(quasi_metric);
  EXPECT_TRUE(manhattan_metric);
}

// With `clutter:` every scored frame holds an off-axis box near the set share of the image, the rows
// count the samples nearer the box's frame, and the report has the clutter table.
TEST_F(P05ManhattanTest, ClutterPutsABoxOfTheSetShareInEveryScoredFrame) {
  std::string text = kP05Spec;
  text += "clutter: {box_share: 0.3}\n";
  auto outcome = RunExperiment(Write(text), *families_, Options("clutter"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  const fs::path exp = dir_ / "clutter" / "tiny_p05";
  auto report = reports::ReadExperimentDir(exp.string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 3u);
  for (const auto& row : report->rows) {
    const double boxes = row.values.at("box_frames");
    EXPECT_EQ(boxes + row.values.at("unplaced_frames"), 3.0) << "poses 0, 4 and 8: a box or none fitted";
    ASSERT_GE(boxes, 1.0);
    EXPECT_EQ(row.values.at("frames"), boxes) << "frames without a box are not scored";
    // Exact depth: the rendered box covers its silhouette's share (0.3) but where furniture or the
    // image's clipping by the near plane differ; the scored normals hold a similar share.
    EXPECT_NEAR(row.values.at("box_pixel_share"), 0.3, 0.03) << row.method;
    EXPECT_GT(row.values.at("box_normal_share"), 0.15) << row.method;
    const double locked = row.values.at("locked_box_count@K00256");
    EXPECT_LE(locked, row.values.at("samples"));
    // The report keeps 10 significant digits of a share.
    EXPECT_NEAR(row.values.at("locked_box@K00256"), locked / row.values.at("samples"), 1e-9);
  }
  const std::string csv = ReadFile((exp / "tables" / "clutter.csv").string()).value();
  EXPECT_NE(csv.find("variant,256,"), std::string::npos) << csv;
}

TEST_F(P05ManhattanTest, BadInputFailsBeforeWorkNamingTheKey) {
  ExpectBadEditsFailBeforeWork(kP05Spec, "tiny_p05", {
      {"[16, 64, 256]", "[16, 256, 64]", "spec.yaml:9:", "strictly ascending"},
      {"threshold_deg: 5", "threshold_deg: 0", "spec.yaml:11:", "threshold_deg"},
      {"outlier_multiplier: 10", "outlier_multiplier: 0.5", "spec.yaml:11:", "outlier_multiplier"},
      {"[ransac, msac, variant]", "[ransac, lmeds]", "spec.yaml:10:", "unknown scorer 'lmeds'"},
      {"seeds: 2", "seeds: 2\nclutter: {box_share: 0.95}", "spec.yaml:14:", "box_share"},
      {"seeds: 2", "seeds: 2\nclutter: {box_share: 0.2, box: {yaw_off_min_deg: 50}}", "spec.yaml:14:", "yaw_off_min_deg"},
  });
}

}  // namespace
}  // namespace perceptbench::experiments
