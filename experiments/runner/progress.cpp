#include "experiments/runner/progress.h"

#include <unistd.h>

#include <cmath>

namespace perceptbench::experiments {

Progress::Progress(std::string label, size_t total, Mode mode, std::FILE* out)
    : label_(std::move(label)), total_(total), mode_(mode), out_(out) {
  if (mode_ == Mode::kAuto) mode_ = ::isatty(::fileno(out_)) ? Mode::kBar : Mode::kLog;
  start_ = last_print_ = std::chrono::steady_clock::now();
}

Progress::~Progress() {
  if (mode_ != Mode::kQuiet) Print(true);
}

std::string Progress::Format(const std::string& label, size_t done, size_t total, double elapsed_s,
                             double since_first_s) {
  const bool steady = done >= 2 && since_first_s > 0 && done < total;
  const double rate = steady ? (done - 1) / since_first_s : (elapsed_s > 0 ? done / elapsed_s : 0.0);
  char buf[256];
  if (done < total && rate > 0) {
    const double eta = (total - done) / rate;
    std::snprintf(buf, sizeof(buf), "%s  %zu/%zu  %.1f/s  ETA %.0fs", label.c_str(), done, total, rate, eta);
  } else {
    std::snprintf(buf, sizeof(buf), "%s  %zu/%zu  %.1f/s  %.1fs", label.c_str(), done, total, rate, elapsed_s);
  }
  return buf;
}

void Progress::Advance(size_t n) {
  done_ += n;
  if (mode_ == Mode::kQuiet) return;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = mode_ == Mode::kBar ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_first_) {
    has_first_ = true;
    first_done_ = now;
  }
  if (now - last_print_ < interval) return;
  last_print_ = now;
  Print(false);
}

void Progress::Print(bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since_first = has_first_ ? std::chrono::duration<double>(now - first_done_).count() : -1.0;
  const std::string line = Format(label_, done_.load(), total_, elapsed, since_first);
  if (mode_ == Mode::kBar) {
    const int width = 24;
    const int filled = total_ ? static_cast<int>(std::lround(width * double(done_) / total_)) : width;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(out_, "\r[%s] %s%s", bar.c_str(), line.c_str(), final_line ? "\n" : "");
  } else {
    std::fprintf(out_, "progress: %s\n", line.c_str());
  }
  std::fflush(out_);
}

}  // namespace perceptbench::experiments
