// Per-stage wall-clock times of one method call (normals, descriptor, search, ...), in milliseconds.
// Every method result carries one; experiments aggregate them (median and p90 over repeats).
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace perceptbench {

/// One named stage and its accumulated wall-clock time.
struct StageTime {
  std::string stage;  // stable snake_case name, e.g. "normals" (appears in CSV columns)
  double ms = 0.0;    // milliseconds, steady clock
};

/// Named stage -> milliseconds, in the order stages were first recorded.
struct StageTimes {
  std::vector<StageTime> stages;

  /// Adds `ms` to `stage` (creating it at the end when new).
  void Add(const std::string& stage, double ms) {
    for (auto& s : stages) {
      if (s.stage == stage) {
        s.ms += ms;
        return;
      }
    }
    stages.push_back({stage, ms});
  }
  /// Milliseconds recorded for `stage`, 0 when absent.
  double Get(const std::string& stage) const {
    for (const auto& s : stages) {
      if (s.stage == stage) return s.ms;
    }
    return 0.0;
  }
  bool Has(const std::string& stage) const {
    for (const auto& s : stages) {
      if (s.stage == stage) return true;
    }
    return false;
  }
  /// Sum over all stages, milliseconds.
  double TotalMs() const {
    double total = 0.0;
    for (const auto& s : stages) total += s.ms;
    return total;
  }
  /// Adds every stage of `other` (e.g. the per-segment times of a scene).
  void Merge(const StageTimes& other) {
    for (const auto& s : other.stages) Add(s.stage, s.ms);
  }
};

/// Times a scope into `times->Add(stage, ...)` on destruction (or on Stop(), whichever comes first).
/// `times` may be null (then nothing is recorded). Not copyable.
class ScopedStageTimer {
 public:
  ScopedStageTimer(StageTimes* times, std::string stage)
      : times_(times), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~ScopedStageTimer() { Stop(); }
  ScopedStageTimer(const ScopedStageTimer&) = delete;
  ScopedStageTimer& operator=(const ScopedStageTimer&) = delete;

  /// Records the elapsed time once; later calls do nothing.
  void Stop() {
    if (times_ == nullptr) return;
    const auto elapsed = std::chrono::steady_clock::now() - start_;
    times_->Add(stage_, std::chrono::duration<double, std::milli>(elapsed).count());
    times_ = nullptr;
  }

 private:
  StageTimes* times_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace perceptbench
