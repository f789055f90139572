// The p15 task families: planning (trial counts, stable ids) and tiny end-to-end runs with real
// clouds, a real registered classifier and real report files.
#include "experiments/families/p15_vosch/p15_families.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "datasets/core/atomic_file.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFig4Header = R"(title: tiny
task: p15_synthetic_noise
paper: {citation: none}
seed: 5
)";

class P15FamiliesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p15_families_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / (name + ".yaml")).string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  Result<std::unique_ptr<PlannedExperiment>> Plan(const std::string& path) {
    PB_ASSIGN_OR_RETURN(ExperimentSpec spec, LoadExperimentSpec(path, RunSize::kFull));
    return families_.Plan(spec);
  }
  RunOptions Options(const std::string& out) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 2;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  /// Every row of <out>/<id>/results.csv is within the family's declared row schema.
  void ExpectRowsDeclared(const std::string& path, const std::string& out, const std::string& id) {
    auto plan = Plan(path);
    ASSERT_TRUE(plan.ok()) << plan.status().message();
    const kit::RowSchema* schema = (*plan)->RowFields();
    ASSERT_NE(schema, nullptr);
    auto report = reports::ReadExperimentDir((dir_ / out / id).string());
    ASSERT_TRUE(report.ok()) << report.status().message();
    ASSERT_FALSE(report->rows.empty());
    for (const auto& row : report->rows) EXPECT_TRUE(schema->CheckRow(row).ok()) << schema->CheckRow(row).message();
  }
  std::map<std::string, double> Metrics(const std::string& out, const std::string& id) {
    auto report = reports::ReadExperimentDir((dir_ / out / id).string());
    EXPECT_TRUE(report.ok()) << report.status().message();
    std::map<std::string, double> m;
    if (report.ok()) {
      for (const auto& metric : report->metrics) m[metric.name] = metric.value;
    }
    return m;
  }

  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(P15FamiliesTest, Fig4PlansThePapersProtocolWithStableIds) {
  const std::string path = Write("fig4", std::string("id: fig4_plan\n") + kFig4Header + R"(dataset: {}
protocol: {}
methods:
  - {name: pcl_vfh_nn}
)");
  auto plan = Plan(path);
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  // 7 shapes x 7 colours x 5 examples x 10 noise levels x 2 rotation conditions (paper Sec. VI-B).
  const auto& ids = (*plan)->TrialIds();
  ASSERT_EQ(ids.size(), 49u * 5 * 10 * 2);
  EXPECT_EQ(ids.front(), "rotation=none/sigma_mm=0.5/object=cylinder_red/example=0");
  EXPECT_EQ(ids.back(), "rotation=random/sigma_mm=5/object=die_purple/example=4");
  std::set<std::string> unique(ids.begin(), ids.end());
  EXPECT_EQ(unique.size(), ids.size());
  auto again = Plan(path);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ((*again)->TrialIds(), ids);
}

TEST_F(P15FamiliesTest, Fig4RejectsBadKeys) {
  auto bad_shape = Plan(Write("bad1", std::string("id: bad1\n") + kFig4Header +
                                          "dataset: {shapes: [cube, teapot]}\nprotocol: {}\nmethods: [{name: pcl_vfh_nn}]\n"));
  ASSERT_FALSE(bad_shape.ok());
  EXPECT_NE(bad_shape.status().message().find("teapot"), std::string::npos);
  auto bad_method = Plan(Write("bad2", std::string("id: bad2\n") + kFig4Header +
                                           "dataset: {}\nprotocol: {}\nmethods: [{name: no_such_method}]\n"));
  ASSERT_FALSE(bad_method.ok());
  EXPECT_NE(bad_method.status().message().find("no_such_method"), std::string::npos);
}

TEST_F(P15FamiliesTest, Fig4TinyRunEndToEnd) {
  const std::string path = Write("fig4_tiny", std::string("id: fig4_tiny\n") + kFig4Header + R"(dataset:
  shapes: [cube, sphere]
  colours: [red, blue]
  points_per_object: 3000
protocol:
  examples_per_object: 2
  sigmas_mm: [0.5, 3.0]
  rotations: [none]
methods:
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
)");
  auto outcome = RunExperiment(path, families_, Options("out"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 2u * 2 * 2 * 2);
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto m = Metrics("out", "fig4_tiny");
  ASSERT_TRUE(m.count("accuracy_pct/vfh_nn/rotation=none"));
  ASSERT_TRUE(m.count("accuracy_pct/vfh_nn/rotation=none/sigma_mm=0.5"));
  // VFH sees shape only: cube vs sphere is easy, red vs blue is a coin flip.
  EXPECT_GE(m.at("shape_accuracy_pct/vfh_nn"), 90.0);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "fig4_tiny").string());
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report->line_charts.size(), 1u);
  EXPECT_EQ(report->line_charts[0].series.size(), 1u);
  EXPECT_EQ(report->line_charts[0].series[0].x.size(), 2u);
  ASSERT_EQ(report->confusion_matrices.size(), 1u);
  EXPECT_EQ(report->confusion_matrices[0].labels.size(), 5u);  // 4 objects + "(none)"
  ExpectRowsDeclared(path, "out", "fig4_tiny");
}

// The LSM-vs-SVM claim table: one row per descriptor with both classifiers and rotation, its verdict
// recomputed from the accuracies of the report's metrics.
TEST_F(P15FamiliesTest, Fig4LsmVersusSvmClaimFollowsTheAccuracies) {
  const std::string path = Write("fig4_vs", std::string("id: fig4_vs\n") + kFig4Header + R"(dataset:
  shapes: [cube, sphere]
  colours: [red, blue]
  points_per_object: 1500
protocol:
  examples_per_object: 2
  sigmas_mm: [0.5, 4.0]
  rotations: [none]
methods:
  - {name: p15_grsd2_lsm, label: grsd2_lsm, descriptor: GRSD2, classifier: LSM, params: {pca_dims: 0, subspace_dims: 3}}
  - {name: p15_grsd2_svm, label: grsd2_svm, descriptor: GRSD2, classifier: SVM}
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
)");
  auto outcome = RunExperiment(path, families_, Options("out"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto m = Metrics("out", "fig4_vs");
  auto report = reports::ReadExperimentDir((dir_ / "out" / "fig4_vs").string());
  ASSERT_TRUE(report.ok());
  const reports::Table* versus = nullptr;
  for (const auto& t : report->tables) {
    if (t.id == "fig4_lsm_vs_svm") versus = &t;
  }
  ASSERT_NE(versus, nullptr);
  ASSERT_EQ(versus->rows.size(), 1u);  // GRSD2 x none; VFH has no LSM / SVM pair
  const auto& row = versus->rows[0];
  EXPECT_EQ(row[0], "GRSD2");
  const double low = m.at("accuracy_pct/grsd2_lsm/rotation=none/sigma_mm=0.5") -
                     m.at("accuracy_pct/grsd2_svm/rotation=none/sigma_mm=0.5");
  const double high = m.at("accuracy_pct/grsd2_lsm/rotation=none/sigma_mm=4") -
                      m.at("accuracy_pct/grsd2_svm/rotation=none/sigma_mm=4");
  EXPECT_NEAR(std::stod(row[3]), low, 0.01);
  EXPECT_NEAR(std::stod(row[5]), high, 0.01);
  EXPECT_EQ(row[6], low >= 0 && high < 0 ? "holds" : "refuted");
}

// "VOSCH best" also as the kit's claims (report claims with a verdict from the 95 % interval), one per
// other descriptor of the same classifier and rotation, with the accuracies of the metrics.
TEST_F(P15FamiliesTest, Fig4VoschClaimsCarryTheKitsVerdict) {
  const std::string path = Write("fig4_claims", std::string("id: fig4_claims\n") + kFig4Header + R"(dataset:
  shapes: [cube, sphere]
  colours: [red, blue]
  points_per_object: 1500
protocol:
  examples_per_object: 2
  sigmas_mm: [0.5]
  rotations: [none]
methods:
  - {name: p15_grsd2_svm, label: grsd2_svm, descriptor: GRSD2, classifier: SVM}
  - {name: p15_vosch_svm, label: vosch_svm, descriptor: VOSCH, classifier: SVM}
)");
  auto outcome = RunExperiment(path, families_, Options("out"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto m = Metrics("out", "fig4_claims");
  auto report = reports::ReadExperimentDir((dir_ / "out" / "fig4_claims").string());
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report->claims.size(), 1u);
  const reports::Claim& c = report->claims[0];
  EXPECT_EQ(c.id, "fig4_vosch_above_grsd2_svm_rotation_none");
  ASSERT_TRUE(c.deciding_value.has_value());
  EXPECT_NEAR(*c.deciding_value,
              m.at("accuracy_pct/vosch_svm/rotation=none") - m.at("accuracy_pct/grsd2_svm/rotation=none"), 1e-9);
  EXPECT_NE(c.evidence.find("vosch_svm"), std::string::npos) << c.evidence;
}

constexpr const char* kTurntable = R"(id: turntable_tiny
title: tiny
task: p15_turntable
paper: {citation: none}
seed: 2
database:
  procedural: {categories: [can, box], variants: 1}
  lookalikes: [{base: box_00, permutation: gbr}]
turntable: {step_deg: 90, radius_m: 0.8, width: 160, height: 120}
protocol: {leave_out: angle}
methods:
  - {name: pcl_vfh_nn}
)";

TEST_F(P15FamiliesTest, TurntablePlansAngleMajorIdsAndRunsEndToEnd) {
  const std::string path = Write("turntable", kTurntable);
  auto plan = Plan(path);
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const auto& ids = (*plan)->TrialIds();
  ASSERT_EQ(ids.size(), 3u * 4);  // (can, box, box look-alike) x 4 turntable angles
  EXPECT_EQ(ids[0], "angle_deg=000/object=can_00");
  EXPECT_EQ(ids[2], "angle_deg=000/object=box_00_gbr");
  EXPECT_EQ(ids[3], "angle_deg=090/object=can_00");
  auto outcome = RunExperiment(path, families_, Options("tt"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto m = Metrics("tt", "turntable_tiny");
  ASSERT_TRUE(m.count("train_accuracy_pct/pcl_vfh_nn"));
  ASSERT_TRUE(m.count("loo_accuracy_pct/pcl_vfh_nn"));
  // Every training view is its own nearest neighbour; held-out views can only do worse.
  EXPECT_EQ(m.at("train_accuracy_pct/pcl_vfh_nn"), 100.0);
  EXPECT_LE(m.at("loo_accuracy_pct/pcl_vfh_nn"), 100.0);
  EXPECT_GT(m.at("mean_points_per_view"), 50.0);
  ExpectRowsDeclared(path, "tt", "turntable_tiny");
}

// Leave-one-out per view: one fold per trial, each trained without its own view and released after
// it; training two methods side by side gives the same rows as one at a time.
TEST_F(P15FamiliesTest, TurntableViewFoldsDoNotDependOnTrainingThreads) {
  std::string text = kTurntable;
  text.replace(text.find("leave_out: angle"), 16, "leave_out: view");
  text.replace(text.find("  - {name: pcl_vfh_nn}"), 22,
               "  - {name: pcl_vfh_nn}\n  - {name: p15_grsd2_svm, label: grsd2_svm, descriptor: GRSD2, classifier: SVM}");
  std::string one = text, two = text;
  one.replace(one.find("id: turntable_tiny"), 18, "id: tt_one");
  two.replace(two.find("id: turntable_tiny"), 18, "id: tt_two");
  one += "training_threads: 1\n";
  two += "training_threads: 2\n";
  auto a = RunExperiment(Write("tt_one", one), families_, Options("threads"));
  auto b = RunExperiment(Write("tt_two", two), families_, Options("threads"));
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(a->failed_rows, 0u);
  auto ra = reports::ReadExperimentDir((dir_ / "threads" / "tt_one").string());
  auto rb = reports::ReadExperimentDir((dir_ / "threads" / "tt_two").string());
  ASSERT_TRUE(ra.ok() && rb.ok());
  ASSERT_EQ(ra->rows.size(), 3u * 4 * 2);
  for (size_t i = 0; i < ra->rows.size(); ++i) {
    EXPECT_EQ(ra->rows[i].labels, rb->rows[i].labels) << ra->rows[i].trial_id;
    EXPECT_EQ(ra->rows[i].values, rb->rows[i].values) << ra->rows[i].trial_id;
  }
  // Every view is its own fold: the nearest training view of a held-out view is never itself.
  auto m = Metrics("threads", "tt_one");
  EXPECT_EQ(m.at("train_accuracy_pct/pcl_vfh_nn"), 100.0);
  EXPECT_TRUE(m.count("loo_accuracy_pct/grsd2_svm"));
}

// Table III conditions: "scene_of" reuses another condition's scene layout and sensor noise, so a
// control that changes nothing else sees exactly the same clusters; it must name an earlier condition.
constexpr const char* kNovelViews = R"(id: novel_tiny
title: tiny
task: p15_novel_views
paper: {citation: none}
seed: 4
database:
  procedural: {categories: [can, box], variants: 1}
turntable: {step_deg: 90, radius_m: 0.8, width: 160, height: 120}
conditions:
  - {name: first, label: "first", objects: [can_00, box_00]}
  - {name: again, label: "again", objects: [can_00, box_00], scene_of: first}
  - {name: other, label: "other", objects: [can_00, box_00]}
viewpoints:
  - {azimuth_deg: 0, height_m: 1.4, distance_m: 0.9}
camera: {width: 320, height: 240, noise: kinect}
methods:
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
)";

TEST_F(P15FamiliesTest, NovelViewsSceneOfSharesTheSceneAndTheNoise) {
  auto outcome = RunExperiment(Write("novel", kNovelViews), families_, Options("nv"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto report = reports::ReadExperimentDir((dir_ / "nv" / "novel_tiny").string());
  ASSERT_TRUE(report.ok());
  std::map<std::string, std::map<std::string, double>> points;  // condition -> object -> cluster points
  for (const auto& r : report->rows) {
    if (!r.values.count("points")) continue;
    const std::string condition = r.trial_id.substr(std::string("condition=").size(), r.trial_id.find('/') - 10);
    points[condition][r.labels.at("truth")] = r.values.at("points");
  }
  ASSERT_EQ(points["first"].size(), 2u);
  EXPECT_EQ(points["first"], points["again"]);   // same poses, same noise: the same clusters
  EXPECT_NE(points["first"], points["other"]);   // its own streams: another scene

  ExpectRowsDeclared(Write("novel", kNovelViews), "nv", "novel_tiny");

  std::string bad = kNovelViews;
  bad.replace(bad.find("scene_of: first"), 15, "scene_of: later");
  auto plan = Plan(Write("novel_bad", bad));
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.status().message().find("scene_of: 'later' is not a condition listed before this one"), std::string::npos)
      << plan.status().message();
}

// Table III's paper column comes from paper.published, one entry per cell named "Table III <condition |
// total>, <descriptor> + <classifier>"; a cell without an entry is n/a.
TEST_F(P15FamiliesTest, NovelViewsComparesCellsWithPaperPublished) {
  std::string text = kNovelViews;
  text.replace(text.find("paper: {citation: none}"), 23, R"(paper:
  citation: none
  published:
    - {quantity: "Table III first, VFH + NN", value: 42, unit: "%"}
    - {quantity: "Table III total, VFH + NN", value: 12.5, unit: "%", metric: "table3_pct/VFH/NN/total"})");
  auto outcome = RunExperiment(Write("novel_paper", text), families_, Options("np"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto report = reports::ReadExperimentDir((dir_ / "np" / "novel_tiny").string());
  ASSERT_TRUE(report.ok());
  std::map<std::string, std::string> paper;  // condition -> the paper column of table3_vs_paper
  for (const auto& t : report->tables) {
    if (t.id != "table3_vs_paper") continue;
    for (const auto& row : t.rows) paper[row[0]] = row[3];
  }
  EXPECT_EQ(paper["first"], "42.0");
  EXPECT_EQ(paper["again"], "n/a");
  EXPECT_EQ(paper["Total"], "12.5");
  ASSERT_EQ(report->comparisons.size(), 2u);
  EXPECT_TRUE(report->comparisons[1].ours.has_value());
}

TEST_F(P15FamiliesTest, TurntableRejectsBadLookalikes) {
  std::string text = kTurntable;
  const std::string good = "{base: box_00, permutation: gbr}";
  auto bad_perm = Plan(Write("bad_perm", text.replace(text.find(good), good.size(), "{base: box_00, permutation: rgb}")));
  ASSERT_FALSE(bad_perm.ok());
  EXPECT_NE(bad_perm.status().message().find("permutation"), std::string::npos);
  text = kTurntable;
  auto bad_base = Plan(Write("bad_base", text.replace(text.find(good), good.size(), "{base: mug_00, permutation: gbr}")));
  ASSERT_FALSE(bad_base.ok());
  EXPECT_NE(bad_base.status().message().find("mug_00"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::experiments
