#include "datasets/core/data_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "datasets/core/sha256.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

TEST(DataFilesTest, LogKeepsEachPathOnceUntilReset) {
  ResetDataFileLog();
  RecordDataFileRead("/tmp/a/../b.pcd");
  RecordDataFileRead("/tmp/b.pcd");
  RecordDataFileRead("/tmp/a.pcd");
  EXPECT_EQ(DataFilesRead(), (std::vector<std::string>{"/tmp/a.pcd", "/tmp/b.pcd"}));
  ResetDataFileLog();
  EXPECT_TRUE(DataFilesRead().empty());
}

TEST(DataFilesTest, DigestIsSizeAndSha256AndFollowsChanges) {
  const fs::path path = fs::temp_directory_path() / ("pb_data_files_" + std::to_string(::getpid()) + ".bin");
  ASSERT_TRUE(WriteFileAtomic(path.string(), "first").ok());
  auto first = DigestDataFile(path.string());
  ASSERT_TRUE(first.ok()) << first.status().message();
  EXPECT_EQ(first->bytes, 5);
  EXPECT_EQ(first->sha256, Sha256Hex("first"));
  // The cache is keyed by size and modification time: a rewritten file is hashed again.
  ASSERT_TRUE(WriteFileAtomic(path.string(), "second!").ok());
  auto second = DigestDataFile(path.string());
  ASSERT_TRUE(second.ok()) << second.status().message();
  EXPECT_EQ(second->bytes, 7);
  EXPECT_EQ(second->sha256, Sha256Hex("second!"));
  fs::remove(path);
  EXPECT_EQ(DigestDataFile(path.string()).status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace perceptbench
