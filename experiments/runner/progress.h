// Progress of long work: a bar (done/total, rate, ETA) on a terminal, plain periodic log lines
// otherwise (CI logs, Slurm output files). Thread-safe: workers call Advance().
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace perceptbench::experiments {

class Progress {
 public:
  enum class Mode { kAuto, kBar, kLog, kQuiet };
  Progress(std::string label, size_t total, Mode mode = Mode::kAuto, std::FILE* out = stderr);
  ~Progress();  // prints the final line
  void Advance(size_t n = 1);

  /// The text of one status line, e.g. "render_check  12/42  3.1/s  ETA 10s" (exposed for tests).
  /// `since_first_s` is the time since the first unit finished (negative: unknown). With two or more
  /// done, rate and ETA use it, so one-time start-up work inside the first unit (training a
  /// classifier, loading a model set) does not inflate the ETA of everything after it.
  static std::string Format(const std::string& label, size_t done, size_t total, double elapsed_s,
                            double since_first_s = -1.0);

 private:
  void Print(bool final_line);

  std::string label_;
  size_t total_;
  Mode mode_;
  std::FILE* out_;
  std::atomic<size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::chrono::steady_clock::time_point first_done_;  // when done_ first reached 1 (under mutex_)
  bool has_first_ = false;
};

}  // namespace perceptbench::experiments
