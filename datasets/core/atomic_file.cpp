#include "datasets/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace perceptbench {
namespace {

Status Errno(const std::string& what, const std::string& path) {
  return IoError(path + ": " + what + ": " + std::strerror(errno));
}

// Fault injection for the kill test (tests/integration/kill_resume_test.sh): with
// PERCEPTBENCH_TEST_KILL_AT_WRITE=<n> the process kills itself with SIGKILL (as an out-of-memory killer
// or a scheduler's time limit would) right after its n-th atomic write (1-based) is in place, and with
// <n>:mid when half of that write's bytes are in its temp file. Unset or malformed: no effect.
struct KillPoint {
  unsigned long write = 0;  // 0: never
  bool mid = false;
};

const KillPoint& TestKillPoint() {
  static const KillPoint point = [] {
    KillPoint p;
    const char* text = std::getenv("PERCEPTBENCH_TEST_KILL_AT_WRITE");
    if (text == nullptr) return p;
    char* end = nullptr;
    p.write = std::strtoul(text, &end, 10);
    p.mid = std::strcmp(end, ":mid") == 0;
    if (*end != '\0' && !p.mid) p.write = 0;
    return p;
  }();
  return point;
}

// Counts this process's atomic writes; the number of the one starting now.
unsigned long NextWriteNumber() {
  static std::atomic<unsigned long> writes{0};
  return ++writes;
}

}  // namespace

Status WriteFileAtomic(const std::string& path, std::string_view contents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) return IoError(path + ": cannot create directory: " + ec.message());
  }
  const unsigned long write_number = NextWriteNumber();
  const bool killed_here = TestKillPoint().write == write_number;
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Errno("cannot create temp file", tmp);
  // At the kill test's mid-write point only the first half of the bytes is written (then SIGKILL).
  const bool kill_mid = killed_here && TestKillPoint().mid;
  const size_t end = kill_mid ? contents.size() / 2 : contents.size();
  size_t written = 0;
  while (written < end) {
    const ssize_t n = ::write(fd, contents.data() + written, end - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      Status s = Errno("write failed", tmp);
      ::close(fd);
      ::unlink(tmp.c_str());
      return s;
    }
    written += static_cast<size_t>(n);
  }
  if (kill_mid) ::raise(SIGKILL);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    Status s = Errno("fsync/close failed", tmp);
    ::unlink(tmp.c_str());
    return s;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    Status s = Errno("rename failed", path);
    ::unlink(tmp.c_str());
    return s;
  }
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: some file systems refuse directory fsync
    ::close(dfd);
  }
  if (killed_here) ::raise(SIGKILL);
  return Status::Ok();
}

Result<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (!std::filesystem::exists(path)) return NotFound(path + ": no such file");
    return IoError(path + ": cannot open for reading");
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return IoError(path + ": read failed");
  return ss.str();
}

}  // namespace perceptbench
