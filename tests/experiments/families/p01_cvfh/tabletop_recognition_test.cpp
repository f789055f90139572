// The p01 table-top recognition family end to end on a tiny configuration: real scene composition,
// real OSMesa renders with the Kinect noise model, real PCL segmentation, a real registered
// PoseEstimator, real stable planes and the real affordance labels file.
#include "experiments/families/p01_cvfh/tabletop_recognition.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "build_info.h"
#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

/// `paper`: the body of the paper block after its citation (e.g. a `tables:` entry), indented by 2.
std::string Spec(const std::string& scenes, const std::string& extra = "", const std::string& paper = "") {
  return R"(id: tiny_p01
title: tiny
task: p01_tabletop_recognition
paper:
  citation: none
)" + paper + R"(seed: 5
dataset: {kind: procedural, categories: [cylinder, ball, book, open_box, mug, bowl]}
affordance_labels: )" +
         std::string(PB_SOURCE_DIR) + R"(/experiments/p01_cvfh/affordances.json
scenes: )" + scenes + R"(
train_views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
camera: {width: 320, height: 240}
noise: {model: kinect}
segmentation: {min_cluster_points: 40}
methods:
  - {name: pcl_vfh_nn_pose, label: vfh_a, params: {max_hypotheses: 1}}
  - {name: pcl_vfh_nn_pose, label: vfh_b, params: {max_hypotheses: 5}}
)" + extra;
}

class P01TabletopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p01_tabletop_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  Result<reports::ExperimentReport> Run(const std::string& text) {
    RunOptions o;
    o.out_root = (dir_ / "out").string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    auto outcome = RunExperiment(Write(text), families_, o);
    if (!outcome.ok()) return outcome.status();
    EXPECT_EQ(outcome->failed_rows, 0u);
    return reports::ReadExperimentDir((dir_ / "out" / "tiny_p01").string());
  }
  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(P01TabletopTest, ScenesAreSegmentedAndEveryObjectIsScoredWithTable1Layout) {
  auto report = Run(Spec("{objects_per_scene: [2, 3], num_occluders: 1, min_gap_m: 0.03}", "",
                         R"(  tables:
    - id: table1
      title: "Table I"
      columns:
        - {key: vfh_a, header: "VFH N=1", values: [2, 1]}
)"));
  ASSERT_TRUE(report.ok()) << report.status().message();
  EXPECT_EQ(report->rows.size(), 10u);  // (2 + 3 objects) x 2 methods
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  EXPECT_EQ(metrics.at("objects/vfh_a"), 5);
  // Objects stand >= 3 cm apart (footprint circles), above the 2 cm clustering tolerance.
  EXPECT_GE(metrics.at("segmented_rate/vfh_a"), 0.8);
  EXPECT_GE(metrics.at("topn_rate/vfh_b"), metrics.at("recognition_rate/vfh_b"));
  EXPECT_LE(metrics.at("recognition_ci95_low/vfh_a"), metrics.at("recognition_rate/vfh_a"));
  EXPECT_GE(metrics.at("recognition_ci95_high/vfh_a"), metrics.at("recognition_rate/vfh_a"));
  // The scores beside the strict one: visual and strict both need the right model.
  for (const char* L : {"vfh_a", "vfh_b"}) {
    const std::string l = L;
    EXPECT_GE(metrics.at("model_rate/" + l), metrics.at("visual_rate/" + l)) << L;
    EXPECT_GE(metrics.at("model_rate/" + l), metrics.at("recognition_rate/" + l)) << L;
    EXPECT_LE(metrics.at("visual_ci95_low/" + l), metrics.at("visual_rate/" + l)) << L;
  }
  for (const auto& r : report->rows) {
    if (r.values.count("model_correct") && r.values.at("model_correct") > 0.5) {
      ASSERT_TRUE(r.values.count("vsd")) << r.trial_id;
      EXPECT_GE(r.values.at("vsd"), 0.0) << r.trial_id;
      EXPECT_LE(r.values.at("vsd"), 1.0) << r.trial_id;
      const bool visual = r.values.at("vsd") < 0.3 && r.values.at("mssd_over_diameter") <= 0.2;
      EXPECT_EQ(r.values.at("visual_correct"), visual ? 1.0 : 0.0) << r.trial_id;
    } else {
      EXPECT_EQ(r.values.at("visual_correct"), 0.0) << r.trial_id;
    }
  }
  const reports::Table* scores = nullptr;
  for (const auto& t : report->tables) {
    if (t.id == "scores") scores = &t;
  }
  ASSERT_NE(scores, nullptr);
  EXPECT_EQ(scores->rows.size(), 2u);
  EXPECT_NE(scores->title.find("geometric symmetries"), std::string::npos) << scores->title;
  for (const auto& r : report->rows) {
    // The ground-truth pose always rests on one of the model's stable planes (the scene generator
    // drops objects onto stable hull faces; our stable planes must contain them).
    ASSERT_TRUE(r.labels.count("true_pose")) << r.trial_id;
    EXPECT_NE(r.labels.at("true_pose"), "(none)") << r.trial_id << " " << r.labels.at("model");
    EXPECT_TRUE(r.values.count("segmented"));
    // The ball is symmetric under every rotation about its centre: with the right model there is
    // no rotation error about any axis.
    if (r.labels.at("category") == "ball" && r.values.count("rot_err_deg")) {
      EXPECT_EQ(r.values.at("rot_err_deg"), 0.0) << r.trial_id;
    }
  }
  const reports::Table* table1 = nullptr;
  for (const auto& t : report->tables) {
    if (t.id == "table1") table1 = &t;
  }
  ASSERT_NE(table1, nullptr);
  ASSERT_EQ(table1->rows.size(), 4u);  // 2 scenes + Total + Percentage
  EXPECT_EQ(table1->rows[0][2], "2/2");  // paper column
  EXPECT_EQ(table1->rows[2][0], "Total");
  EXPECT_EQ(table1->rows[2][2], "3/5");
  ASSERT_EQ(table1->columns.size(), 6u);  // scene, ours, paper, diff, objects in view, not segmentable
  EXPECT_EQ(table1->columns[4], "objects in view");
  EXPECT_EQ(table1->rows[2][4], "5/5");  // every object in view
}

// Camera 0 looks at object 0 only, so on a large table other objects can fall outside the image
// (0 visible pixels). A draw is kept only when every object lies inside the image with enough
// visible pixels to be segmented; objects out of view are never scored as recognition failures.
TEST_F(P01TabletopTest, EveryScoredObjectIsInViewOfTheCamera) {
  // A 1.6 x 1.1 m table spreads the objects beyond the field of view around object 0 (with this seed
  // the first draw of both scenes has an object out of view; the redraws find all in view).
  const std::string scenes =
      "{objects_per_scene: [4, 4], num_occluders: 1, min_gap_m: 0.03, table_size_x_m: 1.6, table_size_y_m: 1.1";
  // With a single draw (no redraw) some objects are out of view: they are counted apart (not_in_view)
  // and kept out of the denominator, not counted as failures.
  auto first_draw = Run(Spec(scenes + ", max_view_redraws: 1}"));
  ASSERT_TRUE(first_draw.ok()) << first_draw.status().message();
  int out_of_view = 0;
  for (const auto& r : first_draw->rows) {
    if (r.method != "vfh_a") continue;
    out_of_view += r.values.at("visible_px") == 0 || r.values.at("in_frame_fraction") < 1.0;
  }
  EXPECT_GT(out_of_view, 0) << "the large table should put some object out of view on the first draw";
  std::map<std::string, double> first_metrics;
  for (const auto& m : first_draw->metrics) first_metrics[m.name] = m.value;
  EXPECT_GT(first_metrics.at("not_in_view/vfh_a"), 0);
  EXPECT_EQ(first_metrics.at("objects/vfh_a") + first_metrics.at("not_in_view/vfh_a"), 8);

  fs::remove_all(dir_ / "out");
  auto report = Run(Spec(scenes + "}"));
  ASSERT_TRUE(report.ok()) << report.status().message();
  EXPECT_EQ(report->rows.size(), 16u);  // 8 objects x 2 methods
  for (const auto& r : report->rows) {
    EXPECT_GT(r.values.at("visible_px"), 0) << r.trial_id;
    EXPECT_GE(r.values.at("visible_px"), 40) << r.trial_id;  // min_cluster_points of the spec
    EXPECT_EQ(r.values.at("in_frame_fraction"), 1.0) << r.trial_id;
    EXPECT_EQ(r.values.at("in_view"), 1.0) << r.trial_id;
    EXPECT_TRUE(r.values.count("segmentable")) << r.trial_id;
  }
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  EXPECT_EQ(metrics.at("objects/vfh_a"), 8);  // the denominator: every object, all in view
  EXPECT_EQ(metrics.at("not_in_view/vfh_a"), 0);
  EXPECT_TRUE(metrics.count("not_segmentable/vfh_a"));
  const reports::Table* summary = nullptr;
  for (const auto& t : report->tables) {
    if (t.id == "recognition") summary = &t;
  }
  ASSERT_NE(summary, nullptr);
  EXPECT_NE(std::find(summary->columns.begin(), summary->columns.end(), "not_segmentable"), summary->columns.end());
}

TEST_F(P01TabletopTest, ObjectsThatCannotBeArrangedOnTheTableAreDrawnOneFewerAndSaidSo) {
  // Six objects with their gaps do not fit on a 0.4 x 0.3 m table in any of the 3 draws: the scene is
  // drawn again with one object fewer until it fits, and every row of it names the drop.
  auto report = Run(Spec("{objects_per_scene: [6], min_gap_m: 0.03, table_size_x_m: 0.4, table_size_y_m: 0.3, "
                         "max_view_redraws: 3}"));
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_FALSE(report->rows.empty());
  const double placed = report->rows.front().values.at("scene_objects");
  EXPECT_LT(placed, 6);
  EXPECT_GE(placed, 1);
  EXPECT_EQ(report->rows.size(), 2 * static_cast<size_t>(placed));  // every placed object x 2 methods
  const std::string said = "composed with " + std::to_string(static_cast<int>(placed)) + " of the 6 drawn objects";
  for (const auto& r : report->rows) {
    EXPECT_EQ(r.status, reports::RowStatus::kOk) << r.trial_id << ": " << r.message;
    EXPECT_EQ(r.values.at("scene_objects"), placed) << r.trial_id;
    EXPECT_NE(r.message.find(said), std::string::npos) << r.trial_id << ": " << r.message;
  }
}

TEST_F(P01TabletopTest, OcclusionSweepDrawsALineChart) {
  auto report = Run(Spec("{visible_fraction_bins: [[0.5, 0.8], [0.8, 1.0]], scenes_per_bin: 1, min_objects: 2, "
                         "max_objects: 2, num_occluders: 1, min_gap_m: 0.03, occluder_max_gap_m: 0.05}"));
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->line_charts.size(), 1u);
  EXPECT_EQ(report->line_charts[0].series.size(), 2u);
  EXPECT_EQ(report->rows.size(), 4u);  // 2 bins x 1 scene x the target only x 2 methods
  for (const auto& r : report->rows) {
    ASSERT_TRUE(r.values.count("bin"));
    EXPECT_EQ(r.labels.at("role"), "target");
    EXPECT_NE(r.trial_id.find("/object=1"), std::string::npos);
  }
}

TEST_F(P01TabletopTest, BadSpecsAreRejectedBeforeAnyWork) {
  RunOptions o;
  o.out_root = (dir_ / "bad").string();
  o.progress = Progress::Mode::kQuiet;
  auto unknown_method = RunExperiment(Write(Spec("{objects_per_scene: [2]}") + "  - {name: nope}\n"), families_, o);
  ASSERT_FALSE(unknown_method.ok());
  EXPECT_NE(unknown_method.status().message().find("nope"), std::string::npos);
  auto two_modes = RunExperiment(Write(Spec("{objects_per_scene: [2], count: 3}")), families_, o);
  ASSERT_FALSE(two_modes.ok());
  EXPECT_NE(two_modes.status().message().find("exactly one"), std::string::npos);
  auto too_many = RunExperiment(Write(Spec("{objects_per_scene: [7]}")), families_, o);
  ASSERT_FALSE(too_many.ok());
  // paper.tables: a column must name a method label, and table1 is the only table laid out.
  auto unknown_column = RunExperiment(
      Write(Spec("{objects_per_scene: [2]}", "", "  tables:\n    - {id: table1, columns: [{key: nope, values: [1]}]}\n")),
      families_, o);
  ASSERT_FALSE(unknown_column.ok());
  EXPECT_NE(unknown_column.status().message().find("not a method label of this experiment"), std::string::npos)
      << unknown_column.status().message();
  auto unknown_table = RunExperiment(
      Write(Spec("{objects_per_scene: [2]}", "", "  tables:\n    - {id: table2, columns: [{key: vfh_a, values: [1]}]}\n")),
      families_, o);
  ASSERT_FALSE(unknown_table.ok());
  EXPECT_NE(unknown_table.status().message().find("lays out table 'table1' only, not 'table2'"), std::string::npos)
      << unknown_table.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
