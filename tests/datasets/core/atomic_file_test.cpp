#include "datasets/core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFileTest, WritesAndReplacesWholeFileCreatingParents) {
  const fs::path d = test_support::FreshTempDir("atomic_write");
  const std::string path = (d / "a" / "b" / "out.txt").string();
  ASSERT_TRUE(WriteFileAtomic(path, "first").ok());
  ASSERT_TRUE(WriteFileAtomic(path, "second, longer").ok());
  EXPECT_EQ(ReadFile(path).value(), "second, longer");
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path())) {
    EXPECT_EQ(e.path().filename(), "out.txt") << "temp file left behind";
  }
  fs::remove_all(d);
}

TEST(AtomicFileTest, MissingFileIsNotFoundAndUnwritableDirIsIoError) {
  EXPECT_EQ(ReadFile("/nonexistent/x").status().code(), StatusCode::kNotFound);
  const Status s = WriteFileAtomic("/proc/definitely/not/writable.txt", "x");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/proc/definitely/not"), std::string::npos) << s.message();
}

// A writer killed at random points leaves either the old complete file or the new one, never a mix.
TEST(AtomicFileTest, KilledWriterNeverLeavesTornFile) {
  const fs::path d = test_support::FreshTempDir("atomic_kill");
  const std::string path = (d / "result.csv").string();
  const std::string old_contents(1 << 20, 'a'), new_contents(1 << 20, 'b');
  ASSERT_TRUE(WriteFileAtomic(path, old_contents).ok());
  for (int trial = 0; trial < 20; ++trial) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (;;) {
        WriteFileAtomic(path, new_contents);
        WriteFileAtomic(path, old_contents);
      }
    }
    ::usleep(1000 * (1 + trial % 7));
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    const std::string seen = ReadFile(path).value();
    ASSERT_TRUE(seen == old_contents || seen == new_contents) << "torn file after kill " << trial;
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace perceptbench
