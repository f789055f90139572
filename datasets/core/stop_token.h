// A stop request that long loops poll: the running command's first SIGINT/SIGTERM (the CLI sets the
// flag, experiments/runner/commands.h), handed down by the runner (WorkerContext::stop()) to the
// family kit's training and the families' loops over views and samples. A loop that sees the
// request returns Stopped(); the runner does not store a trial cut short that way, so --resume
// computes it again.
#pragma once

#include <atomic>
#include <string>

#include "datasets/core/status.h"

namespace perceptbench {

class StopToken {
 public:
  /// A token that never stops.
  StopToken() = default;
  /// Stops once `*flag` is true; `flag` (may be null: never) must outlive the token.
  explicit StopToken(const std::atomic<bool>* flag) : flag_(flag) {}

  bool stop_requested() const { return flag_ != nullptr && flag_->load(std::memory_order_relaxed); }
  /// Stopped(what) once a stop is requested, else Ok: `PB_RETURN_IF_ERROR(stop.Check("rendering views"))`.
  Status Check(const std::string& what) const;

 private:
  const std::atomic<bool>* flag_ = nullptr;
};

/// The status of work given up on a stop request: "<what>: stopped (the run was asked to stop)".
inline Status Stopped(const std::string& what) { return Unavailable(what + ": stopped (the run was asked to stop)"); }

inline Status StopToken::Check(const std::string& what) const { return stop_requested() ? Stopped(what) : Status::Ok(); }

}  // namespace perceptbench
