// Runs a function in a forked child process under limits (reliability.md G1: isolation of untrusted parsers).
// The child runs `work`, sends its returned bytes back through a pipe and exits with _exit (no atexit handlers,
// no destructors of the parent's statics). The parent enforces a wall-clock deadline (SIGKILL on expiry) and
// classifies how the child ended. POSIX only.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace perceptbench {

struct IsolatedCallResult {
  enum class Outcome {
    kOk,           // work() returned; `payload` holds its bytes
    kCrashed,      // the child died from a signal (SIGSEGV, SIGABRT, SIGBUS, SIGKILL from the OOM killer, ...)
    kTimeout,      // the deadline passed; the child was killed
    kOutOfMemory,  // work() threw std::bad_alloc (typically at the RLIMIT_AS cap)
    kFailed,       // fork/pipe failed, work() threw something else, or the child exited non-zero
  };
  Outcome outcome = Outcome::kFailed;
  std::string payload;
  std::string detail;  // human-readable cause, e.g. "signal 11 (Segmentation fault)"
};

/// Forks, runs `work` in the child with RLIMIT_AS = memory_limit_mb (<= 0: no limit; never applied under
/// AddressSanitizer, whose shadow memory needs a huge address space) and no core dumps, and waits at most
/// `timeout_s` seconds for it to finish. `work` must not start threads or rely on other threads of the parent.
IsolatedCallResult RunIsolated(const std::function<std::string()>& work, double timeout_s, int64_t memory_limit_mb);

}  // namespace perceptbench
