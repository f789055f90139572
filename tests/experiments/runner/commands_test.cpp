// The CLI's stop signals (InstallStopSignalHandlers), in a forked child standing in for a run whose
// current trial never ends: the first SIGINT asks it to stop after the current trials and says so;
// a second signal (SIGTERM here) ends it at once with exit 130.
#include "experiments/runner/commands.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <string>
#include <thread>

namespace perceptbench::experiments {
namespace {

// Reads from `fd` until `needle` has arrived or the pipe closes; returns all that was read.
std::string ReadUntil(int fd, const std::string& needle) {
  std::string text;
  char buffer[256];
  while (text.find(needle) == std::string::npos) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 60000) <= 0) break;
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
  }
  return text;
}

TEST(StopSignalsTest, FirstSignalStopsAfterCurrentTrialsSecondStopsNowWithExit130) {
  int err[2], events[2];
  ASSERT_EQ(::pipe(err), 0);
  ASSERT_EQ(::pipe(events), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::dup2(err[1], STDERR_FILENO);
    static std::atomic<bool> stop{false};
    InstallStopSignalHandlers(&stop);
    [[maybe_unused]] ssize_t n = ::write(events[1], "r", 1);  // handlers installed
    while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    n = ::write(events[1], "s", 1);  // the stop request reached the run
    for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the current trial never ends
  }
  ::close(err[1]);
  ::close(events[1]);
  EXPECT_EQ(ReadUntil(events[0], "r"), "r");
  ::kill(pid, SIGINT);
  EXPECT_EQ(ReadUntil(events[0], "s"), "s");
  EXPECT_NE(ReadUntil(err[0], "stopping after the current trials").find("stopping after the current trials"),
            std::string::npos);
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), 0) << "the first signal ended the process";
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_NE(ReadUntil(err[0], "stopping now").find("stopping now"), std::string::npos);
  ::close(err[0]);
  ::close(events[0]);
}

}  // namespace
}  // namespace perceptbench::experiments
