#include "experiments/runner/library_output.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "tests/support/test_support.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// Points fds 1 and 2 at `path` for the test's lifetime (the "terminal" the capture must restore),
// then back at what they were.
class RedirectedTerminal {
 public:
  explicit RedirectedTerminal(const std::string& path) {
    std::fflush(stdout);
    std::fflush(stderr);
    out_ = ::dup(1);
    err_ = ::dup(2);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
  }
  ~RedirectedTerminal() {
    std::fflush(stdout);
    std::fflush(stderr);
    ::dup2(out_, 1);
    ::dup2(err_, 2);
    ::close(out_);
    ::close(err_);
  }

 private:
  int out_ = -1, err_ = -1;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

ino_t InodeOf(int fd) {
  struct stat st {};
  ::fstat(fd, &st);
  return st.st_ino;
}

TEST(LibraryOutputTest, TrialOutputGoesToTheTrialAndTheRestBackToTheTerminal) {
  const fs::path d = test_support::FreshTempDir("library_output");
  const fs::path terminal = d / "terminal.txt";
  std::string log;
  ino_t during = 0, restored = 0, terminal_inode = 0;
  {
    const RedirectedTerminal redirect(terminal.string());
    terminal_inode = InodeOf(2);
    {
      const LibraryOutputCapture capture(true);
      ASSERT_TRUE(capture.active());
      during = InodeOf(2);
      std::fprintf(capture.terminal(), "progress line\n");
      std::fflush(capture.terminal());
      const TrialOutputMark mark = BeginTrialOutput();
      std::fprintf(stderr, "\x1b[1;33m[pcl::Feature] warning from stderr\x1b[0m\n");
      std::printf("Vertex pair not in list 1 (from stdout, unflushed)\n");
      std::cerr << "vtk: Both axes are equally easy/difficult to disambiguate\n";
      log = EndTrialOutput(mark);
      std::fprintf(stderr, "written between trials\n");
    }
    restored = InodeOf(2);
  }
  EXPECT_NE(during, terminal_inode) << "fd 2 was not redirected during the capture";
  EXPECT_EQ(restored, terminal_inode) << "fd 2 was not restored";
  EXPECT_NE(log.find("[pcl::Feature] warning from stderr\n"), std::string::npos) << log;
  EXPECT_EQ(log.find('\x1b'), std::string::npos) << "colour codes are kept: " << log;
  EXPECT_NE(log.find("Vertex pair not in list 1"), std::string::npos) << log;
  EXPECT_NE(log.find("equally easy/difficult"), std::string::npos) << log;
  EXPECT_EQ(log.find("other trial"), std::string::npos) << "one trial at a time is exact: " << log;
  const std::string seen = Slurp(terminal);
  EXPECT_NE(seen.find("progress line"), std::string::npos) << seen;
  EXPECT_NE(seen.find("written between trials"), std::string::npos) << "output outside trials was dropped: " << seen;
  EXPECT_EQ(seen.find("warning from stderr"), std::string::npos) << "trial output reached the terminal: " << seen;
  EXPECT_EQ(seen.find("Vertex pair"), std::string::npos) << seen;
  fs::remove_all(d);
}

TEST(LibraryOutputTest, OverlappingTrialsSayTheirLinesMayBeShared) {
  const fs::path d = test_support::FreshTempDir("library_output_overlap");
  std::string first, second;
  {
    const RedirectedTerminal redirect((d / "terminal.txt").string());
    const LibraryOutputCapture capture(true);
    const TrialOutputMark a = BeginTrialOutput();
    const TrialOutputMark b = BeginTrialOutput();
    std::fprintf(stderr, "from one of them\n");
    first = EndTrialOutput(a);
    second = EndTrialOutput(b);
  }
  EXPECT_NE(first.find("1 other trial(s) ran at the same time"), std::string::npos) << first;
  EXPECT_NE(second.find("1 other trial(s) ran at the same time"), std::string::npos) << second;
  EXPECT_NE(first.find("from one of them"), std::string::npos);
  fs::remove_all(d);
}

TEST(LibraryOutputTest, DisabledCaptureLeavesTheDescriptorsAlone) {
  const ino_t before = InodeOf(2);
  const LibraryOutputCapture capture(false);
  EXPECT_FALSE(capture.active());
  EXPECT_EQ(capture.terminal(), stderr);
  EXPECT_EQ(InodeOf(2), before);
  const TrialOutputMark mark = BeginTrialOutput();
  EXPECT_LT(mark.offset, 0);
  EXPECT_EQ(EndTrialOutput(mark), "");
  EXPECT_EQ(TerminalErrorFd(), 2);
}

}  // namespace
}  // namespace perceptbench::experiments
