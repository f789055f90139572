#include "experiments/runner/library_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <utility>
#include <vector>

namespace perceptbench::experiments {
namespace {

// A trial's log keeps at most this much (the first bytes): a library that prints in a loop must not
// fill the disk through the logs either.
constexpr int64_t kMaxTrialLogBytes = 1 << 20;

std::atomic<int> g_terminal_err{STDERR_FILENO};

struct CaptureState {
  std::mutex mutex;
  int file = -1;               // the anonymous capture file (fds 1 and 2 point at it)
  int saved_out = -1, saved_err = -1;
  int in_flight = 0;
  uint64_t begun = 0;          // trials begun so far
  std::vector<std::pair<int64_t, int64_t>> taken;  // byte ranges some trial's log took
};

CaptureState& State() {
  static CaptureState* state = new CaptureState();  // leaked: used until exit, no destruction order
  return *state;
}

// An unlinked file in $TMPDIR (or /tmp), opened for appending and reading.
int OpenAnonymousFile() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/perceptbench_console.XXXXXX";
  const int fd = ::mkostemp(pattern.data(), O_CLOEXEC | O_APPEND);
  if (fd >= 0) ::unlink(pattern.c_str());
  return fd;
}

int64_t FileSize(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 ? static_cast<int64_t>(st.st_size) : 0;
}

std::string ReadRange(int fd, int64_t begin, int64_t end) {
  std::string text(static_cast<size_t>(std::max<int64_t>(0, end - begin)), '\0');
  size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::pread(fd, text.data() + got, text.size() - got, begin + static_cast<int64_t>(got));
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  text.resize(got);
  return text;
}

void WriteAll(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

// `text` without ANSI colour sequences (ESC '[' ... final byte), which PCL writes when it started on a
// terminal.
std::string WithoutColours(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\x1b' && i + 1 < text.size() && text[i + 1] == '[') {
      size_t j = i + 2;
      while (j < text.size() && !(text[j] >= 0x40 && text[j] <= 0x7e)) ++j;
      i = j;  // skips the final byte too
      continue;
    }
    out += text[i];
  }
  return out;
}

// The bytes of [0, end) that no trial took, in order.
std::string Untaken(int fd, int64_t end, std::vector<std::pair<int64_t, int64_t>> taken) {
  std::sort(taken.begin(), taken.end());
  std::string out;
  int64_t at = 0;
  for (const auto& [b, e] : taken) {
    if (b > at) out += ReadRange(fd, at, b);
    at = std::max(at, e);
  }
  if (end > at) out += ReadRange(fd, at, end);
  return out;
}

}  // namespace

LibraryOutputCapture::LibraryOutputCapture(bool enabled) {
  if (!enabled) return;
  CaptureState& s = State();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.file >= 0) return;
  std::fflush(stdout);
  std::fflush(stderr);
  const int file = OpenAnonymousFile();
  const int saved_out = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  const int saved_err = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  const int terminal = saved_err >= 0 ? ::fcntl(saved_err, F_DUPFD_CLOEXEC, 3) : -1;
  std::FILE* terminal_stream = terminal >= 0 ? ::fdopen(terminal, "w") : nullptr;
  if (file < 0 || saved_out < 0 || saved_err < 0 || terminal_stream == nullptr ||
      ::dup2(file, STDOUT_FILENO) < 0 || ::dup2(file, STDERR_FILENO) < 0) {
    // Cannot capture (no temp space, no descriptors): the output stays on the terminal.
    if (saved_out >= 0) ::dup2(saved_out, STDOUT_FILENO);
    if (saved_err >= 0) ::dup2(saved_err, STDERR_FILENO);
    for (int fd : {file, saved_out, saved_err}) {
      if (fd >= 0) ::close(fd);
    }
    if (terminal_stream != nullptr) std::fclose(terminal_stream);
    else if (terminal >= 0) ::close(terminal);
    return;
  }
  s.file = file;
  s.saved_out = saved_out;
  s.saved_err = saved_err;
  s.taken.clear();
  g_terminal_err = saved_err;
  active_ = true;
  terminal_ = terminal_stream;
}

LibraryOutputCapture::~LibraryOutputCapture() {
  if (!active_) return;
  CaptureState& s = State();
  std::lock_guard<std::mutex> lock(s.mutex);
  std::fflush(stdout);
  std::fflush(stderr);
  std::fflush(terminal_);
  const std::string rest = Untaken(s.file, FileSize(s.file), s.taken);
  ::dup2(s.saved_out, STDOUT_FILENO);
  ::dup2(s.saved_err, STDERR_FILENO);
  g_terminal_err = STDERR_FILENO;
  WriteAll(STDERR_FILENO, rest);
  for (int fd : {s.file, s.saved_out, s.saved_err}) ::close(fd);
  s.file = s.saved_out = s.saved_err = -1;
  std::fclose(terminal_);
}

TrialOutputMark BeginTrialOutput() {
  CaptureState& s = State();
  std::lock_guard<std::mutex> lock(s.mutex);
  TrialOutputMark mark;
  if (s.file < 0) return mark;
  std::fflush(stdout);  // what an earlier trial left in the stdio buffer belongs before this mark
  mark.offset = FileSize(s.file);
  mark.sequence = s.begun++;
  mark.others_in_flight = s.in_flight++;
  return mark;
}

std::string EndTrialOutput(const TrialOutputMark& mark) {
  if (mark.offset < 0) return "";
  CaptureState& s = State();
  std::lock_guard<std::mutex> lock(s.mutex);
  --s.in_flight;
  if (s.file < 0) return "";
  std::fflush(stdout);
  const int64_t end = FileSize(s.file);
  s.taken.emplace_back(mark.offset, end);
  if (end == mark.offset) return "";
  const int64_t kept_end = std::min(end, mark.offset + kMaxTrialLogBytes);
  std::string log = "# Console output of libraries (PCL, VTK, ...) while this trial ran.\n";
  const uint64_t others = static_cast<uint64_t>(mark.others_in_flight) + (s.begun - mark.sequence - 1);
  if (others > 0) {
    log += "# " + std::to_string(others) + " other trial(s) ran at the same time (--threads > 1): some lines may be " +
           "theirs. A run with --threads 1 attributes every line exactly.\n";
  }
  log += WithoutColours(ReadRange(s.file, mark.offset, kept_end));
  if (kept_end < end) log += "\n# ... " + std::to_string(end - kept_end) + " more bytes not kept\n";
  return log;
}

int TerminalErrorFd() { return g_terminal_err.load(std::memory_order_relaxed); }

}  // namespace perceptbench::experiments
