// The p07_database family (experiments/families/p07_odufinder/p07_database.h) end to end on a tiny
// rendered database: queries that are copies of database images are retrieved at rank 1 by the
// plain tree whether their objects were added to the unchanged tree or trained with it, the added
// images are counted and the no-rebuild claim and Table I are reported; bad input fails before any
// work at file:line:col naming the key. EvenlySpread on hand values.
#include "experiments/families/p07_odufinder/p07_database.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

// Queries rendered exactly as the database images (same views, framing and background; the query
// views' yaw offset, 25 degrees unless set, at 0): with one document per query (single_document) and
// the idf weights on both sides (idf_on_db_vectors; the default weights the query only, so a copy is
// not at distance 0) each query's own database image scores 0, the best.
constexpr const char* kP07DatabaseSpec = R"(id: tiny_p07_database
title: tiny
task: p07_database
paper: {citation: none}
seed: 5
camera: {width: 320, height: 240}
databases:
  small:
    products: {categories: [box, can], instances_per_category: 2}
    views: {kind: yaw_ring, count: 2, elevation_deg: 10, radius_m: 0.6}
    frame_fill: 0.9
    background_grey: 1.0
    added_objects: 1
    methods:
      - {name: p07_odufinder, label: rebuilt, params: {scoring: single_document, tree: {branching: 4, depth: 3, idf_on_db_vectors: true}}}
      - {name: p07_odufinder, label: added, adding: add_without_rebuild, params: {scoring: single_document, tree: {branching: 4, depth: 3, idf_on_db_vectors: true}}}
queries: {views: {kind: yaw_ring, count: 2, elevation_deg: 10, yaw_offset_deg: 0, radius_m: 0.6}, frame_fill: 0.9, background_grey: 1.0}
speed_goals:
  - {quantity: "small build", metric: "train_s/small/rebuilt", at_most: 100, unit: "s"}
)";

class P07DatabaseTest : public FamilyRunTest {
 protected:
  P07DatabaseTest() : FamilyRunTest("pb_p07_database") {}
};

TEST_F(P07DatabaseTest, CopiesOfDatabaseImagesRankFirstWithAndWithoutRebuild) {
  auto outcome = RunExperiment(Write(kP07DatabaseSpec), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  const std::filesystem::path exp = dir_ / "run" / "tiny_p07_database";
  auto report = reports::ReadExperimentDir(exp.string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 2u);
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.values.at("objects"), 4.0);
    EXPECT_EQ(row.values.at("images"), 8.0) << "4 products x 2 views";
    EXPECT_GT(row.values.at("features"), 8.0);
    EXPECT_EQ(row.values.at("queries"), 8.0) << "every object x 2 query views";
    EXPECT_EQ(row.values.at("queries_added"), 2.0) << "the added object's 2 views, in both rows";
    EXPECT_EQ(row.values.at("top1"), 1.0) << row.method;
    EXPECT_EQ(row.values.at("top1_added"), 1.0) << row.method;
    const bool added = row.method == "added";
    EXPECT_EQ(row.values.at("added_images"), added ? 2.0 : 0.0) << row.method;
    EXPECT_EQ(row.labels.at("adding"), added ? "add_without_rebuild" : "all_at_once");
    EXPECT_EQ(row.timings_ms.count("add"), added ? 1u : 0u) << row.method;
  }
  ASSERT_EQ(report->claims.size(), 1u);
  EXPECT_EQ(report->claims[0].id, "no_rebuild_small");
  EXPECT_EQ(report->claims[0].deciding_value.value_or(-1), 0.0) << "2 of 2 on both sides";
  const std::string table1 = ReadFile((exp / "tables" / "table1.csv").string()).value();
  EXPECT_NE(table1.find("small"), std::string::npos);
  const std::string goals = ReadFile((exp / "tables" / "speed_goals.csv").string()).value();
  EXPECT_NE(goals.find("train_s/small/rebuilt"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(exp / "tables" / "no_rebuild.csv"));
}

TEST_F(P07DatabaseTest, BadInputFailsAtItsPosition) {
  struct Case {
    std::string from, to, line, expect;
  };
  const std::vector<Case> cases = {
      {"    added_objects: 1\n", "    added_objects: 0\n", "spec.yaml:16:", "add_without_rebuild needs"},
      {"adding: add_without_rebuild", "adding: sometimes", "spec.yaml:16:", "adding must be"},
      {"{name: p07_odufinder, label: rebuilt, params: {scoring: single_document, tree: {branching: 4, depth: 3, idf_on_db_vectors: true}}}",
       "{name: opencv_bf_ratio, label: rebuilt}", "spec.yaml:15:", "builds p07_odufinder databases"},
      {"tree: {branching: 4, depth: 3, idf_on_db_vectors: true}}}\n      - {name",
       "tree: {branching: 1, depth: 3, idf_on_db_vectors: true}}}\n      - {name",
       "spec.yaml:15:", "branching"},
      {"train_s/small/rebuilt", "train_s/small/nothing", "spec.yaml:19:", "not a metric of this experiment"},
  };
  for (const Case& c : cases) {
    std::string text = kP07DatabaseSpec;
    ASSERT_NE(text.find(c.from), std::string::npos) << c.from;
    text.replace(text.find(c.from), c.from.size(), c.to);
    auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
    ASSERT_FALSE(outcome.ok()) << c.to;
    EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput) << c.to;
    EXPECT_NE(outcome.status().message().find(c.line), std::string::npos) << outcome.status().message();
    EXPECT_NE(outcome.status().message().find(c.expect), std::string::npos) << outcome.status().message();
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad" / "tiny_p07_database" / "trials")) << c.to;
  }
}

TEST(P07EvenlySpread, PicksCountIndicesSpreadOverTheOrder) {
  EXPECT_EQ(p07::EvenlySpread(10, 3), (std::vector<bool>{false, false, false, true, false, false, true, false, false, true}));
  EXPECT_EQ(p07::EvenlySpread(4, 0), std::vector<bool>(4, true)) << "0 = every index";
  EXPECT_EQ(p07::EvenlySpread(4, 4), std::vector<bool>(4, true));
  const std::vector<bool> ten = p07::EvenlySpread(51, 10);
  EXPECT_EQ(std::count(ten.begin(), ten.end(), true), 10);
}

}  // namespace
}  // namespace perceptbench::experiments
