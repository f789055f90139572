// The p01 OSD segmentation family on a folder laid out like the published mOSD (README.md, learn/,
// test/), written by the test: `split` selects learn, test or both; scene types come from the README;
// the unorganized test scene is segmented as it is; the organized scene's picture colours its clusters
// by match.
#include "experiments/families/p01_cvfh/osd_segmentation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "datasets/core/atomic_file.h"
#include "experiments/families/kit/overlay_picture.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/datasets/real/synthetic_osd.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

std::string OsdSpec(const std::string& keys) {
  return R"(id: tiny_osd
title: tiny
task: p01_osd_segmentation
paper: {citation: none}
seed: 1
segmentation: {plane_distance_m: 0.01, cluster_tolerance_m: 0.02, min_cluster_points: 150}
)" + keys;
}

class OsdSegmentationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_osd_family_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ASSERT_TRUE(testing_osd::WriteDatabase(dir_ / "data"));
    data_root_.Set(dir_ / "data");
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result<RunOutcome> Run(const std::string& keys) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, OsdSpec(keys)).ok());
    RunOptions o;
    o.out_root = (dir_ / "out").string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    return RunExperiment(path, families_, o);
  }
  fs::path dir_;
  testing_osd::ScopedDataRoot data_root_;
  FamilyRegistry families_;
};

TEST_F(OsdSegmentationTest, SplitTestReadsTheTestScenesWithReadmeTypes) {
  auto outcome = Run("split: test\n");
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_osd").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 2u);
  EXPECT_EQ(report->rows[0].trial_id, "scene=test03");
  EXPECT_EQ(report->rows[0].labels.at("scene_type"), "boxes");
  EXPECT_EQ(report->rows[1].trial_id, "scene=test16");
  EXPECT_EQ(report->rows[1].labels.at("scene_type"), "stacked_boxes");
  EXPECT_EQ(report->rows[1].message, "unorganized cloud (224000 x 1)");
  for (const auto& r : report->rows) {
    EXPECT_EQ(r.status, reports::RowStatus::kOk) << r.trial_id << ": " << r.message;
    EXPECT_EQ(r.values.at("objects"), 2) << r.trial_id;
    EXPECT_EQ(r.values.at("recall"), 1.0) << r.trial_id;
    EXPECT_EQ(r.values.at("precision"), 1.0) << r.trial_id;
  }
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  EXPECT_EQ(metrics.at("scenes_scored/p01_tabletop_segmentation"), 2);
  EXPECT_EQ(metrics.at("recall/stacked_boxes/p01_tabletop_segmentation"), 1.0);
  // The organized scene's picture: both clusters match (precision 1), so their outlines are green and
  // nothing is red or yellow; the unorganized scene has no image grid and no picture.
  const fs::path exp = dir_ / "out" / "tiny_osd";
  ASSERT_TRUE(report->rows[0].labels.count("picture"));
  const cv::Mat picture = cv::imread((exp / report->rows[0].labels.at("picture")).string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(picture.empty());
  std::map<std::string, int> colours;
  for (int v = 0; v < picture.rows; ++v) {
    for (int u = 0; u < picture.cols; ++u) {
      const cv::Vec3b p = picture.at<cv::Vec3b>(v, u);
      const kit::Rgb c{p[2], p[1], p[0]};
      colours["green"] += c == kit::kCorrectColour;
      colours["red"] += c == kit::kWrongColour;
      colours["yellow"] += c == kit::kMissedColour;
    }
  }
  EXPECT_GT(colours["green"], 100);
  EXPECT_EQ(colours["red"], 0);
  EXPECT_EQ(colours["yellow"], 0);
  EXPECT_FALSE(report->rows[1].labels.count("picture") && !report->rows[1].labels.at("picture").empty());
  std::ifstream html(exp / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("<a href=\"" + report->rows[0].labels.at("picture") + "\"><img"), std::string::npos);
}

TEST_F(OsdSegmentationTest, SplitAllReadsBothAndScenesNameTheirSplit) {
  auto all = Run("split: all\n");
  ASSERT_TRUE(all.ok()) << all.status().message();
  EXPECT_EQ(all->planned, 3u);  // learn0, test3, test16
  auto named = Run("split: all\nscenes: [test16, learn0]\n");
  ASSERT_TRUE(named.ok()) << named.status().message();
  EXPECT_EQ(named->planned, 2u);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_osd").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 2u);
  EXPECT_EQ(report->rows[0].trial_id, "scene=test16");
  EXPECT_EQ(report->rows[1].trial_id, "scene=learn00");
}

TEST_F(OsdSegmentationTest, BadSplitOrSceneIsBadInputBeforeAnyWork) {
  auto ambiguous = Run("split: all\nscenes: [3]\n");
  ASSERT_FALSE(ambiguous.ok());
  EXPECT_NE(ambiguous.status().message().find("name scenes with their split"), std::string::npos)
      << ambiguous.status().message();
  auto absent = Run("split: test\nscenes: [4]\n");
  ASSERT_FALSE(absent.ok());
  EXPECT_NE(absent.status().message().find("scene test4 is not in"), std::string::npos) << absent.status().message();
  auto bad = Run("split: train\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("expected learn | test | all"), std::string::npos) << bad.status().message();
}

// Every listed segmenter has a row per scene, its method column naming it; the organized one skips the
// unorganized scene; each finds both boxes of the others, and the head-to-head table has a line per
// (type, segmenter).
TEST_F(OsdSegmentationTest, RowsCarryEachSegmenter) {
  auto outcome = Run("split: all\nsegmenters: [p01_tabletop_segmentation, pcl_organized_segmentation, "
                     "pcl_lccp_segmentation]\n");
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_osd").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 9u);  // learn0, test3, test16 x 3 segmenters
  std::map<std::string, int> rows_of;
  for (const auto& r : report->rows) {
    ++rows_of[r.method];
    if (r.method == "pcl_organized_segmentation" && r.trial_id == "scene=test16") {
      EXPECT_EQ(r.status, reports::RowStatus::kSkipped);
      EXPECT_NE(r.message.find("needs an image grid"), std::string::npos) << r.message;
      continue;
    }
    ASSERT_EQ(r.status, reports::RowStatus::kOk) << r.method << " " << r.trial_id << ": " << r.message;
    EXPECT_EQ(r.values.at("recall"), 1.0) << r.method << " " << r.trial_id;
    EXPECT_EQ(r.values.at("precision"), 1.0) << r.method << " " << r.trial_id;
  }
  EXPECT_EQ(rows_of["p01_tabletop_segmentation"], 3);
  EXPECT_EQ(rows_of["pcl_organized_segmentation"], 3);
  EXPECT_EQ(rows_of["pcl_lccp_segmentation"], 3);
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  EXPECT_EQ(metrics.at("scenes_scored/pcl_organized_segmentation"), 2);
  EXPECT_EQ(metrics.at("scenes_scored/pcl_lccp_segmentation"), 3);
  EXPECT_EQ(metrics.at("recall/pcl_lccp_segmentation"), 1.0);
  const auto h2h = std::find_if(report->tables.begin(), report->tables.end(),
                                [](const reports::Table& t) { return t.id == "osd_head_to_head"; });
  ASSERT_NE(h2h, report->tables.end());
  // boxes: 3 segmenters; stacked_boxes (test16, unorganized): 2, the organized one skipped it; all: 3.
  EXPECT_EQ(h2h->rows.size(), 8u);
}

TEST_F(OsdSegmentationTest, UnknownSegmenterIsBadInputAtItsPosition) {
  auto bad = Run("segmenters: [p01_tabletop_segmentation, watershed]\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidInput);
  const std::string& m = bad.status().message();
  EXPECT_NE(m.find("spec.yaml:7:41:"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown segmenter 'watershed'"), std::string::npos) << m;
  auto twice = Run("segmenters: [pcl_lccp_segmentation, pcl_lccp_segmentation]\n");
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.status().message().find("listed twice"), std::string::npos) << twice.status().message();
}

// A split whose folder the data root lacks is skipped with the missing path, not an error.
TEST_F(OsdSegmentationTest, AbsentSplitFolderIsSkippedWithThePath) {
  fs::remove_all(dir_ / "data" / "osd" / "test");
  auto outcome = Run("split: test\n");
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_osd").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 1u);
  EXPECT_EQ(report->rows[0].trial_id, "split=test");
  EXPECT_EQ(report->rows[0].status, reports::RowStatus::kSkipped);
  EXPECT_NE(report->rows[0].message.find((dir_ / "data" / "osd" / "test").string()), std::string::npos)
      << report->rows[0].message;
}

}  // namespace
}  // namespace perceptbench::experiments
