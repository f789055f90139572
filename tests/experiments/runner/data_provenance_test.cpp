// summary.json records the data root and a content hash of every data file an experiment read, and
// `compare` says when two runs read different data. The data: a tiny mOSD-like folder the test writes.
#include "experiments/runner/data_provenance.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "reports/compare.h"
#include "reports/report_writer.h"
#include "tests/datasets/real/synthetic_osd.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

class DataProvenanceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_data_provenance_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Runs a test-split OSD experiment on the data root `data` into `out`.
  Result<reports::ExperimentReport> RunOn(const fs::path& data, const std::string& out) {
    data_root_.Set(data);
    const std::string spec = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(spec, R"(id: tiny_osd
title: tiny
task: p01_osd_segmentation
paper: {citation: none}
seed: 1
split: test
scenes: [3]
)").ok());
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    auto outcome = RunExperiment(spec, families_, o);
    if (!outcome.ok()) return outcome.status();
    return reports::ReadExperimentDir((dir_ / out / "tiny_osd").string());
  }
  fs::path dir_;
  testing_osd::ScopedDataRoot data_root_;
  FamilyRegistry families_;
};

TEST_F(DataProvenanceTest, RunsOnDifferentDataDifferInTheirDataHashAndCompareSaysSo) {
  ASSERT_TRUE(testing_osd::WriteDatabase(dir_ / "data_a", 0.10));
  ASSERT_TRUE(testing_osd::WriteDatabase(dir_ / "data_b", 0.12));  // test3's boxes stand 2 cm taller
  ASSERT_TRUE(testing_osd::WriteDatabase(dir_ / "data_a_copy", 0.10));
  auto a = RunOn(dir_ / "data_a", "out_a");
  ASSERT_TRUE(a.ok()) << a.status().message();
  auto b = RunOn(dir_ / "data_b", "out_b");
  ASSERT_TRUE(b.ok()) << b.status().message();
  auto copy = RunOn(dir_ / "data_a_copy", "out_copy");
  ASSERT_TRUE(copy.ok()) << copy.status().message();

  const nlohmann::json& data_a = (*a->provenance)["data"];
  EXPECT_EQ(data_a["root"], fs::canonical(dir_ / "data_a").string());
  ASSERT_EQ(data_a["file_count"], 2);  // the README (scene types) and the scene read
  EXPECT_EQ(data_a["files"][0]["path"], "osd/README.md");
  EXPECT_EQ(data_a["files"][1]["path"], "osd/test/test3.pcd");
  EXPECT_EQ(data_a["files"][1]["bytes"], fs::file_size(dir_ / "data_a" / "osd" / "test" / "test3.pcd"));
  EXPECT_EQ(data_a["files"][1]["sha256"].get<std::string>().size(), 64u);
  // Same configuration, so the config hash cannot tell the runs apart; the data hash does.
  EXPECT_EQ((*a->provenance)["run"]["config_hash"], (*b->provenance)["run"]["config_hash"]);
  EXPECT_NE(data_a["hash"], (*b->provenance)["data"]["hash"]);
  // The same bytes under another root hash the same (paths are relative to the data root).
  EXPECT_EQ(data_a["hash"], (*copy->provenance)["data"]["hash"]);

  const auto differ = reports::CompareAll({*a}, {*b});
  ASSERT_EQ(differ.size(), 1u);
  EXPECT_NE(differ[0].data_note.find("the two sides read different data"), std::string::npos) << differ[0].data_note;
  EXPECT_NE(differ[0].data_note.find("differ: osd/test/test3.pcd"), std::string::npos) << differ[0].data_note;
  EXPECT_EQ(differ[0].data_note.find("README"), std::string::npos) << "the README is the same on both sides";
  EXPECT_NE(reports::FormatCompareTable(differ).find("tiny_osd: the two sides read different data"), std::string::npos);
  const auto same = reports::CompareAll({*a}, {*copy});
  EXPECT_EQ(same[0].data_note, "");
}

}  // namespace
}  // namespace perceptbench::experiments
