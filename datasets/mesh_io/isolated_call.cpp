#include "datasets/mesh_io/isolated_call.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <new>
#include <thread>

#if defined(__SANITIZE_ADDRESS__)
#define PB_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PB_UNDER_ASAN 1
#endif
#endif

namespace perceptbench {
namespace {

bool WriteAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// Exit codes of the child (beyond 0 = payload sent).
constexpr int kExitBadAlloc = 3;
constexpr int kExitException = 4;
constexpr int kExitWriteFailed = 5;

[[noreturn]] void ChildMain(int fd, const std::function<std::string()>& work, int64_t memory_limit_mb) {
  struct rlimit no_core = {0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
#ifndef PB_UNDER_ASAN
  if (memory_limit_mb > 0) {
    const rlim_t bytes = static_cast<rlim_t>(memory_limit_mb) << 20;
    struct rlimit as = {bytes, bytes};
    ::setrlimit(RLIMIT_AS, &as);
  }
#else
  (void)memory_limit_mb;
#endif
  int code = 0;
  try {
    const std::string out = work();
    if (!WriteAll(fd, out)) code = kExitWriteFailed;
  } catch (const std::bad_alloc&) {
    code = kExitBadAlloc;
  } catch (...) {
    code = kExitException;
  }
  ::close(fd);
  ::_exit(code);
}

}  // namespace

IsolatedCallResult RunIsolated(const std::function<std::string()>& work, double timeout_s, int64_t memory_limit_mb) {
  using Clock = std::chrono::steady_clock;
  IsolatedCallResult result;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    result.detail = std::string("pipe failed: ") + std::strerror(errno);
    return result;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.detail = std::string("fork failed: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return result;
  }
  if (pid == 0) {
    ::close(fds[0]);
    ChildMain(fds[1], work, memory_limit_mb);
  }
  ::close(fds[1]);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  auto remaining_ms = [&] {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return left > 0 ? static_cast<int>(std::min<long long>(left, 1 << 30)) : 0;
  };
  auto kill_child = [&](const char* why) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ::close(fds[0]);
    result.outcome = IsolatedCallResult::Outcome::kTimeout;
    result.detail = why;
    result.payload.clear();
    return result;
  };
  char buf[1 << 16];
  for (;;) {
    struct pollfd p = {fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, remaining_ms());
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return kill_child("deadline passed while the child was working");
    const ssize_t n = ::read(fds[0], buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      ::close(fds[0]);
      result.detail = std::string("read failed: ") + std::strerror(errno);
      return result;
    }
    if (n == 0) break;  // the child closed its end: finished or died
    result.payload.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      result.detail = std::string("waitpid failed: ") + std::strerror(errno);
      return result;
    }
    if (remaining_ms() == 0) return kill_child("deadline passed while the child was exiting");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    result.outcome = IsolatedCallResult::Outcome::kCrashed;
    result.detail = "signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
    result.payload.clear();
    return result;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 0) {
    result.outcome = IsolatedCallResult::Outcome::kOk;
    return result;
  }
  result.payload.clear();
  if (code == kExitBadAlloc) {
    result.outcome = IsolatedCallResult::Outcome::kOutOfMemory;
    result.detail = "std::bad_alloc";
  } else {
    result.outcome = IsolatedCallResult::Outcome::kFailed;
    result.detail = code == kExitException ? "the child threw an exception"
                    : code == kExitWriteFailed ? "the child could not write its result"
                                               : "the child exited with code " + std::to_string(code);
  }
  return result;
}

}  // namespace perceptbench
