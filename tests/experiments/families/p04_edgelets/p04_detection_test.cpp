// The p04_edgelet_detection family (paper p04) end to end on a tiny configuration: hemisphere training views
// of two tools, seeded table-top test images, the registered template matcher as the detector, every image's
// truth and detections in its rows, the Fig. 7 report, and spec errors at their file:line:col before any work.
#include "experiments/families/p04_edgelets/p04_detection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "datasets/core/data_root.h"
#include "datasets/real/osd.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/runner/runner.h"
#include "reports/csv_writer.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kP04Spec = R"(id: tiny_p04
title: tiny
task: p04_edgelet_detection
paper: {citation: none}
seed: 7
objects: [wood, block]
distractors: [can]
training:
  views: {kind: hemisphere, count: 2, radius_m: 0.85}
images: {count: 3, width: 160, height: 120, targets: [1, 2], distractors: [0, 1]}
evaluation: {pictures: {images: 1}}
methods:
  - {name: opencv_template_matching, label: tm, params: {min_score: 0.3, max_per_template: 2}}
)";

class P04DetectionTest : public FamilyRunTest {
 protected:
  P04DetectionTest() : FamilyRunTest("p04_detection") {}
  std::string Error(const std::string& from, const std::string& to) {
    std::string text = kP04Spec;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
    EXPECT_FALSE(outcome.ok()) << to;
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "tiny_p04")) << "work started for " << to;
    return outcome.ok() ? "" : outcome.status().message();
  }
};

TEST_F(P04DetectionTest, ScoresEveryImageFromItsTruthAndDetections) {
  auto outcome = RunExperiment(Write(kP04Spec), *families_, Options("one"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 3u);
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "one" / "tiny_p04").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 3u);
  int boxes = 0;
  double targets_sum = 0, detections_sum = 0, true_positives_sum = 0;
  for (const auto& row : report->rows) {
    targets_sum += row.values.at("targets");
    detections_sum += row.values.at("detections_count");
    true_positives_sum += row.values.at("true_positives");
    EXPECT_EQ(row.labels.at("method_name"), "opencv_template_matching");
    const auto truth = p04::DecodeBoxes(row.labels.at("truth")).value();
    const double targets = row.values.at("targets") + row.values.at("ignored");
    EXPECT_LE(truth.size(), 2u) << row.trial_id;  // at most targets.max boxes, one per visible target
    EXPECT_EQ(double(truth.size()), targets) << row.trial_id;
    for (const auto& b : truth) {
      EXPECT_TRUE(b.label == "wood" || b.label == "block") << b.label;
      EXPECT_GE(b.x0, 0);
      EXPECT_LE(b.x1, 160);
      EXPECT_LT(b.y0, b.y1);
      EXPECT_GT(b.score, 0);  // the visible fraction
      EXPECT_LE(b.score, 1);
    }
    boxes += int(truth.size());
    const auto found = p04::DecodeBoxes(row.labels.at("detections")).value();
    EXPECT_EQ(double(found.size()), row.values.at("detections_count"));
    EXPECT_EQ(row.values.at("true_positives") + row.values.at("false_positives") <= found.size(), true);
    EXPECT_GE(row.values.at("clutter_share"), 0.0);
    EXPECT_LE(row.values.at("clutter_share"), 1.0);
    EXPECT_GT(row.values.at("distance_m"), 0.45) << row.trial_id;  // robot-head cameras, 0.5-1.1 m
    EXPECT_LT(row.values.at("distance_m"), 1.2) << row.trial_id;
  }
  EXPECT_GE(boxes, 3);  // every image holds at least one target
  // The first image's picture (evaluation.pictures.images = 1) is a PNG artifact, the others have none.
  const std::string picture = report->rows[0].labels.at("picture");
  EXPECT_EQ(picture.rfind("artifacts/", 0), 0u) << picture;
  const auto png = ReadFile((dir_ / "one" / "tiny_p04" / picture).string());
  ASSERT_TRUE(png.ok()) << picture;
  EXPECT_EQ(png->substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(report->rows[1].labels.count("picture") ? report->rows[1].labels.at("picture") : "", "");
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  EXPECT_TRUE(metrics.count("ap_mean/tm"));
  EXPECT_TRUE(metrics.count("detect_ms_median/tm"));
  // The pooled counts behind precision and recall (p04_sweeps' claims): sums over the scored images.
  EXPECT_EQ(metrics.at("targets/tm"), targets_sum);
  EXPECT_EQ(metrics.at("detections/tm"), detections_sum);
  EXPECT_EQ(metrics.at("true_positives/tm"), true_positives_sum);
  EXPECT_GT(targets_sum, 0);
  bool per_object = false;
  for (const auto& t : report->tables) per_object = per_object || (t.id == "per_object" && !t.rows.empty());
  EXPECT_TRUE(per_object);
}

TEST_F(P04DetectionTest, DistractorsAreDistinctModels) {
  // Four distractors of one category (10 variants) per image: drawn with repetition, about half the images
  // would hold a model twice, which the scene composer refuses ("duplicate id").
  std::string text = kP04Spec;
  text.replace(text.find("distractors: [0, 1]"), 19, "distractors: [4, 4]");
  text.replace(text.find("count: 3, width"), 8, "count: 6");
  auto outcome = RunExperiment(Write(text), *families_, Options("distinct"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "distinct" / "tiny_p04").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 6u);
  for (const auto& row : report->rows) EXPECT_EQ(row.values.at("distractors"), 4.0) << row.trial_id;
}

constexpr const char* kP04OsdSpec = R"(id: tiny_p04_osd
title: tiny
task: p04_edgelet_detection
paper: {citation: none}
seed: 7
osd: {split: learn, train: [33], test: [35, 37]}
methods:
  - {name: opencv_template_matching, label: tm, params: {min_score: 0.3, max_per_template: 2}}
)";

TEST_F(P04DetectionTest, OsdScenesAreTheImagesAndTheirSegmentsTheTruth) {
  const auto dir = FindDataPath("osd");
  if (!dir.ok()) GTEST_SKIP() << dir.status().message();
  auto outcome = RunExperiment(Write(kP04OsdSpec), *families_, Options("osd"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 2u);
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "osd" / "tiny_p04_osd").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 2u);
  const auto card = LoadOsdCard().value();
  for (const auto& row : report->rows) {
    // Every ground-truth object of the scene is one truth box of the one class, inside the 640 x 480 image.
    const std::string scene = row.trial_id.substr(row.trial_id.find('=') + 1);
    OsdSceneInfo info{"learn", std::stoi(scene.substr(5)), "", *dir + "/learn/" + scene + ".pcd"};
    const auto loaded = LoadOsdScene(info, card);
    ASSERT_TRUE(loaded.ok()) << loaded.status().message();
    const auto truth = p04::DecodeBoxes(row.labels.at("truth")).value();
    EXPECT_EQ(truth.size(), loaded->objects.size()) << row.trial_id;
    EXPECT_EQ(row.values.at("targets"), double(loaded->objects.size()));
    for (const auto& b : truth) {
      EXPECT_EQ(b.label, p04::kOsdObjectLabel);
      EXPECT_TRUE(b.x0 >= 0 && b.x1 <= 640 && b.y0 >= 0 && b.y1 <= 480 && b.x0 < b.x1 && b.y0 < b.y1);
    }
    EXPECT_GT(row.values.at("distance_m"), 0.5) << row.trial_id;  // the objects stand about 1 m away
    EXPECT_LT(row.values.at("distance_m"), 2.0) << row.trial_id;
  }
}

TEST_F(P04DetectionTest, OsdSpecErrorsNameTheirPosition) {
  const auto dir = FindDataPath("osd");
  if (!dir.ok()) GTEST_SKIP() << dir.status().message();
  auto error = [&](const std::string& from, const std::string& to) {
    std::string text = kP04OsdSpec;
    text.replace(text.find(from), from.size(), to);
    auto outcome = RunExperiment(Write(text), *families_, Options("bad_osd"));
    EXPECT_FALSE(outcome.ok()) << to;
    return outcome.ok() ? std::string() : outcome.status().message();
  };
  EXPECT_NE(error("test: [35, 37]", "test: [36]").find("scene learn36 is not in"), std::string::npos);
  EXPECT_NE(error("test: [35, 37]", "test: [33]").find("also a training scene"), std::string::npos);
  EXPECT_NE(error("seed: 7", "seed: 7\nobjects: [wood]").find("not with osd:"), std::string::npos);
  EXPECT_NE(error("split: learn", "split: tests").find("expected one of the database's splits"), std::string::npos);
}

TEST_F(P04DetectionTest, SpecErrorsNameTheirPositionBeforeAnyWork) {
  const std::string unknown = Error("objects: [wood, block]", "objects: [wood, spanner]");
  EXPECT_NE(unknown.find("spec.yaml:6:17: objects[1]: unknown category 'spanner'"), std::string::npos) << unknown;
  const std::string bad_param = Error("min_score: 0.3", "min_score: 7");
  EXPECT_NE(bad_param.find("spec.yaml:13:5:"), std::string::npos) << bad_param;
  EXPECT_NE(bad_param.find("min_score"), std::string::npos) << bad_param;
  const std::string targets = Error("targets: [1, 2]", "targets: [1, 3]");
  EXPECT_NE(targets.find("spec.yaml:10:"), std::string::npos) << targets;
  EXPECT_NE(targets.find("more targets than objects"), std::string::npos) << targets;
  // One distractor category has 10 distinct models: 11 per image cannot be drawn without a repeat.
  const std::string crowded = Error("distractors: [0, 1]", "distractors: [0, 11]");
  EXPECT_NE(crowded.find("more distractors than distinct models"), std::string::npos) << crowded;
  std::string text = kP04Spec;
  text.replace(text.find("objects: [wood, block]"), 22, "objects: [wood, cup]");
  text.replace(text.find("radius_m: 0.85}"), 15, "radius_m: 0.85}\n  paper_view_counts: true");
  auto no_count = RunExperiment(Write(text), *families_, Options("bad"));
  ASSERT_FALSE(no_count.ok());
  EXPECT_NE(no_count.status().message().find("gives no view count for 'cup'"), std::string::npos)
      << no_count.status().message();
}

TEST_F(P04DetectionTest, RecallStagesOfTheEdgeletDetectorNestAndCoverEveryTarget) {
  // Two tools whose 6 views hold constellations (wood and block at 2 views hold none), at 320 x 240 and
  // p04_fig7's operating point, with the camera effects on the views too.
  std::string text = kP04Spec;
  auto swap = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  swap("objects: [wood, block]", "objects: [wrench, parts_box]");
  swap("count: 2, radius_m: 0.85}", "count: 6, radius_m: 0.85}\n  camera_effects: true");
  swap("width: 160, height: 120", "width: 320, height: 240");
  swap("evaluation: {pictures: {images: 1}}", "evaluation: {recall_stages: true}");
  swap("{name: opencv_template_matching, label: tm, params: {min_score: 0.3, max_per_template: 2}}",
       "{name: p04_edgelets, label: edgelets, params: {alpha: 8, greedy_removal: false, eps: 0.0628, bin_margin: 0.25}}");
  auto outcome = RunExperiment(Write(text), *families_, Options("stages"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "stages" / "tiny_p04").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  const reports::Table* table = nullptr;
  for (const auto& t : report->tables) table = t.id == "recall_stages" ? &t : table;
  ASSERT_NE(table, nullptr);
  ASSERT_FALSE(table->rows.empty());
  auto column = [&](const std::string& name) {
    const auto it = std::find(table->columns.begin(), table->columns.end(), name);
    EXPECT_NE(it, table->columns.end()) << name;
    return size_t(it - table->columns.begin());
  };
  // Each stage counts a subset of the one before it.
  const std::vector<std::pair<std::string, std::string>> nested = {
      {"twins", "view_edgelets"},        {"all_twins", "constellations"}, {"on_path", "all_twins"},
      {"same_key", "on_path"},           {"crowded", "same_key"}, {"pairs_on_instance", "pairs_tried"}, {"prefix_3", "pairs_on_instance"},
      {"prefix_4", "prefix_3"},          {"full_on_instance", "prefix_4"}, {"accepted_right", "verified_right"}};
  for (const auto& row : table->rows) {
    EXPECT_EQ(row[column("method")], "edgelets");
    EXPECT_GT(std::stod(row[column("view_edgelets")]), 0) << row[column("object")];
    EXPECT_GT(std::stod(row[column("pairs_tried")]), 0) << row[column("object")];
    for (const auto& [part, whole] : nested) {
      EXPECT_LE(std::stod(row[column(part)]), std::stod(row[column(whole)])) << part << " " << row[column("object")];
    }
  }
}

TEST(P04BoxRecordsTest, EncodeDecodeRoundTripAndBadText) {
  const std::vector<p04::BoxRecord> boxes = {{"plier", 0.75, 1.5, 2, 30.25, 40, true}, {"wood", -0.5, 0, 0, 1, 1, false}};
  const auto back = p04::DecodeBoxes(p04::EncodeBoxes(boxes)).value();
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].label, "plier");
  EXPECT_DOUBLE_EQ(back[0].score, 0.75);
  EXPECT_DOUBLE_EQ(back[0].x1, 30.25);
  EXPECT_TRUE(back[0].flag);
  EXPECT_DOUBLE_EQ(back[1].score, -0.5);
  EXPECT_FALSE(back[1].flag);
  EXPECT_TRUE(p04::DecodeBoxes("").value().empty());
  EXPECT_FALSE(p04::DecodeBoxes("plier 1 2 3").ok());
}

}  // namespace
}  // namespace perceptbench::experiments
