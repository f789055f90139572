// The p04_edgelet_timing family (paper p04, Figs. 6, 8, 10) end to end on tiny configurations: libraries grown around a
// target with searches stopped at the first correct detection, a two-frame clip under two frame rates, and spec errors
// at their file:line:col before any work.
#include "experiments/families/p04_edgelets/p04_timing_family.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kP04FirstSpec = R"(id: tiny_p04_timing
title: tiny
task: p04_edgelet_timing
paper: {citation: none}
seed: 5
objects: [wrench, parts_box]
training:
  views: {kind: hemisphere, count: 6, radius_m: 0.85}
images: {width: 640, height: 480}
mode: first_detection
first_detection: {targets: [wrench], library_sizes: [1, 2], seeds: 2}
methods:
  - {name: p04_edgelets}
)";

constexpr const char* kP04BudgetSpec = R"(id: tiny_p04_budget
title: tiny
task: p04_edgelet_timing
paper: {citation: none}
seed: 5
objects: [wrench, parts_box]
distractors: [can]
training:
  views: {kind: hemisphere, count: 6, radius_m: 0.85}
images: {width: 640, height: 480}
mode: budget
budget:
  frame_rates: [2, 50]
  library_sizes: [1, 2]
  frames: 2
  seeds: 1
  clip: {objects: 2, distractors: 1, sweep_deg: 20}
  recall_claims: [{library_size: 2, frame_rate: 2}]
methods:
  - {name: p04_edgelets}
)";

class P04TimingFamilyTest : public FamilyRunTest {
 protected:
  P04TimingFamilyTest() : FamilyRunTest("p04_timing_family") {}
  std::string Error(const std::string& spec, const std::string& from, const std::string& to) {
    std::string text = spec;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
    EXPECT_FALSE(outcome.ok()) << to;
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "tiny_p04_timing") || fs::exists(dir_ / "bad" / "tiny_p04_budget"))
        << "work started for " << to;
    return outcome.ok() ? "" : outcome.status().message();
  }
};

TEST_F(P04TimingFamilyTest, GrowsTheLibraryAroundTheTargetAndReportsFig10) {
  auto outcome = RunExperiment(Write(kP04FirstSpec), *families_, Options("one"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 4u);
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "one" / "tiny_p04_timing").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 4u);
  std::set<std::string> libraries;
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.labels.at("focus"), "wrench");
    const double k = row.values.at("library_objects");
    libraries.insert(row.labels.at("library"));
    EXPECT_EQ(row.labels.at("library"), k == 1 ? "wrench" : "parts_box+wrench") << row.trial_id;
    EXPECT_GT(row.values.at("library_entries"), 0);
    EXPECT_GT(row.values.at("library_mb"), 0);
    EXPECT_GT(row.values.at("library_views"), 0);
    EXPECT_EQ(row.values.at("targets"), 1);  // the target alone on the table
    EXPECT_GT(row.values.at("edgelets"), 0);
    if (row.values.at("found") == 1) {
      EXPECT_LE(row.values.at("pairs_to_first"), row.values.at("pairs_tried"));
      EXPECT_EQ(row.values.at("pairs_to_first"),
                row.values.at("pairs_tried"));  // the search stops there
      EXPECT_TRUE(row.timings_ms.count("search_to_first_ms"));
    } else {
      EXPECT_FALSE(row.values.count("pairs_to_first"));
    }
  }
  EXPECT_EQ(libraries.size(), 2u);
  bool table = false;
  for (const auto& t : report->tables) table |= t.id == "fig10" && t.rows.size() == 2;
  EXPECT_TRUE(table);
  int claims = 0;
  for (const auto& c : report->claims)
    claims += c.id == "time_ratio_at_most_2_7_wrench" || c.id == "pairs_ratio_at_most_2_7_wrench";
  EXPECT_EQ(claims, 2);
  // The larger library holds more entries than the target's own.
  double small = 0, large = 0;
  for (const auto& row : report->rows)
    (row.values.at("library_objects") == 1 ? small : large) = row.values.at("library_entries");
  EXPECT_GT(large, small);
}

TEST_F(P04TimingFamilyTest, ScoresEveryBudgetFromOneSearchPerFrame) {
  auto outcome = RunExperiment(Write(kP04BudgetSpec), *families_, Options("budget"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 4u);  // 2 frames x 2 library sizes x 1 seed
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "budget" / "tiny_p04_budget").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  for (const auto& row : report->rows) {
    const double k = row.values.at("library_objects");
    // The frame's focus object alternates over the clip's objects: wrench on frame 0, parts_box on frame 1.
    const std::string focus = row.values.at("frame") == 0 ? "wrench" : "parts_box";
    EXPECT_EQ(row.labels.at("focus"), focus) << row.trial_id;
    EXPECT_EQ(row.labels.at("library"), k == 2 ? "parts_box+wrench" : focus) << row.trial_id;
    EXPECT_LE(row.values.at("targets"), k);
    EXPECT_LE(row.timings_ms.at("search_ms"),
              500.0 + 50.0);  // 1000 / 2 fps, less the line detector
  }
  const reports::Table* fig8 = nullptr;
  for (const auto& t : report->tables) fig8 = t.id == "fig8" ? &t : fig8;
  ASSERT_NE(fig8, nullptr);
  EXPECT_EQ(fig8->rows.size(), 4u);  // 2 library sizes x 2 frame rates
  bool claim = false;
  for (const auto& c : report->claims) claim |= c.id == "recall_at_least_50pct_at_2fps_2_objects";
  EXPECT_TRUE(claim);
}

TEST_F(P04TimingFamilyTest, SpecErrorsNameTheirPositionBeforeAnyWork) {
  EXPECT_NE(Error(kP04FirstSpec, "mode: first_detection", "mode: fastest").find("spec.yaml:"), std::string::npos);
  EXPECT_NE(Error(kP04FirstSpec, "targets: [wrench]", "targets: [hammer]").find("'hammer' is not one of objects"),
            std::string::npos);
  EXPECT_NE(Error(kP04FirstSpec, "library_sizes: [1, 2]", "library_sizes: [1, 3]").find("library_sizes"),
            std::string::npos);
  EXPECT_NE(Error(kP04FirstSpec, "{name: p04_edgelets}", "{name: opencv_template_matching}").find("p04_edgelets only"),
            std::string::npos);
  EXPECT_NE(Error(kP04FirstSpec, "{name: p04_edgelets}", "{name: p04_edgelets, params: {n: 3}}").find("n:"),
            std::string::npos);
  EXPECT_NE(Error(kP04BudgetSpec, "frame_rates: [2, 50]", "frame_rates: [50, 2]").find("ascending"), std::string::npos);
  EXPECT_NE(Error(kP04BudgetSpec, "{library_size: 2, frame_rate: 2}", "{library_size: 2, frame_rate: 3}")
                .find("frame_rate is not one of frame_rates"),
            std::string::npos);
}

}  // namespace
}  // namespace perceptbench::experiments
