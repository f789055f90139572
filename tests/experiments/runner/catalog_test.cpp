// The experiment catalog: each file's suite, and which files `run --all --suite S` runs.
#include "experiments/runner/catalog.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "build_info.h"
#include "datasets/core/atomic_file.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

std::set<std::string> Ids(const std::vector<CatalogEntry>& entries) {
  std::set<std::string> ids;
  for (const auto& e : entries) ids.insert(e.id);
  return ids;
}

TEST(CatalogTest, TheDefaultSuiteLeavesOutNightlyFilesAndTheNightlySuiteRunsEveryFile) {
  const fs::path dir = fs::temp_directory_path() / ("pb_catalog_" + std::to_string(::getpid()));
  ASSERT_TRUE(WriteFileAtomic((dir / "p99_demo" / "table1.yaml").string(), "id: p99_table1\ntitle: T\n").ok());
  ASSERT_TRUE(
      WriteFileAtomic((dir / "p99_demo" / "sweep.yaml").string(), "id: p99_sweep\ntitle: S\nsuite: nightly\n").ok());
  ASSERT_TRUE(WriteFileAtomic((dir / "baselines" / "x.yaml").string(), "id: not_an_experiment\n").ok());
  const auto entries = ListExperiments(dir.string());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].id, "p99_sweep");
  EXPECT_EQ(entries[0].suite, "nightly");
  EXPECT_EQ(entries[1].suite, "default");  // no suite: key
  EXPECT_EQ(Ids(SuiteExperiments(entries, "default")), std::set<std::string>{"p99_table1"});
  EXPECT_EQ(Ids(SuiteExperiments(entries, "nightly")), (std::set<std::string>{"p99_sweep", "p99_table1"}));
  fs::remove_all(dir);
}

// The project's own files: every suite: is a known one, and the head-to-head examples and sanity
// checks (no paper table) are nightly only (README, "Three sizes").
TEST(CatalogTest, HeadToHeadAndSanityFilesAreNightlyOnly) {
  const auto entries = ListExperiments(std::string(PB_SOURCE_DIR) + "/experiments");
  ASSERT_GT(entries.size(), 40u);
  for (const auto& e : entries) {
    EXPECT_TRUE(e.suite == "default" || e.suite == "nightly") << e.path << ": suite " << e.suite;
    const std::string folder = fs::path(e.path).parent_path().filename().string();
    if (folder == "head_to_head" || folder == "sanity") EXPECT_EQ(e.suite, "nightly") << e.path;
  }
}

}  // namespace
}  // namespace perceptbench::experiments
