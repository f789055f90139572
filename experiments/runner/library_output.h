// The libraries' own console output during a run (PCL_WARN / PCL_ERROR, which PCL writes to stderr;
// VTK's output window, which writes to stderr; printf in PCL's bundled Poisson code, which writes
// to stdout) goes to the log of the trial that was running, artifacts/<trial>/log.txt, instead of the
// user's terminal. `run --verbose` leaves it on the terminal.
//
// Mechanism: while a LibraryOutputCapture lives, file descriptors 1 and 2 both point at one anonymous
// temp file opened with O_APPEND; each trial takes the bytes appended between its start and its end
// (stdout is flushed at both ends, stderr is unbuffered). The harness's own output of that time (the
// progress line, the stop-signal message) goes to a duplicate of the original stderr.
//
// Why one process-wide redirect and not one per worker: a process has one descriptor table shared by
// all its threads, so a worker's dup2(2) would redirect every other worker's output as well, and undoing
// it could end another worker's redirect mid-trial. One redirect made before the workers start and
// undone after they have joined never changes a descriptor while a worker may write. (Per-thread
// tables through unshare(CLONE_FILES) would hide descriptors opened by one thread from the others,
// and TBB / OpenMP pool threads would keep whichever table they started with.) The price: with
// --threads above 1 trials that run at the same time share their byte ranges, so a line can appear
// in the log of a trial that did not write it; such logs say so. With --threads 1 attribution is exact.
// Bytes written outside any trial are copied to the terminal when the capture ends.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace perceptbench::experiments {

class LibraryOutputCapture {
 public:
  /// `enabled` false: nothing is redirected and terminal() is stderr. At most one capture is enabled
  /// at a time (a second one is a no-op); create it before the workers start.
  explicit LibraryOutputCapture(bool enabled);
  ~LibraryOutputCapture();
  LibraryOutputCapture(const LibraryOutputCapture&) = delete;
  LibraryOutputCapture& operator=(const LibraryOutputCapture&) = delete;

  bool active() const { return active_; }
  /// Where the harness writes while the capture lives (the original stderr).
  std::FILE* terminal() const { return terminal_; }

 private:
  bool active_ = false;
  std::FILE* terminal_ = stderr;
};

/// Where a trial's captured output starts (returned by BeginTrialOutput).
struct TrialOutputMark {
  int64_t offset = -1;  // -1: no capture was active
  uint64_t sequence = 0;
  int others_in_flight = 0;
};

/// Called by the worker when a trial starts and ends; EndTrialOutput returns the text of the trial's
/// log (empty when the libraries wrote nothing or no capture is active).
TrialOutputMark BeginTrialOutput();
std::string EndTrialOutput(const TrialOutputMark& mark);

/// The descriptor of the user's terminal stderr: the original fd 2 while a capture lives, else 2.
/// Async-signal-safe (for the stop-signal handler).
int TerminalErrorFd();

}  // namespace perceptbench::experiments
