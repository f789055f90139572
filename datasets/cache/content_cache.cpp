#include "datasets/cache/content_cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "datasets/cache/cache_maintenance.h"
#include "datasets/core/atomic_file.h"
#include "datasets/core/sha256.h"

namespace perceptbench {
namespace {

constexpr std::string_view kMagic = "PBCACHE1";

bool ValidKey(const std::string& k) {
  if (k.size() < 16 || k.size() > 128) return false;
  for (char c : k) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

std::string HeaderLine(const std::string& key, size_t size, const std::string& sha) {
  return std::string(kMagic) + " " + key + " " + std::to_string(size) + " " + sha + "\n";
}

// Verifies a blob; on success sets *payload to the stored bytes.
bool Verify(const std::string& blob, const std::string& key, std::string* payload) {
  const size_t nl = blob.find('\n');
  if (nl == std::string::npos || nl > 512) return false;
  const std::string_view header(blob.data(), nl);
  // "PBCACHE1 <key> <size> <sha>"
  const size_t a = header.find(' ');
  const size_t b = a == std::string_view::npos ? a : header.find(' ', a + 1);
  const size_t c = b == std::string_view::npos ? b : header.find(' ', b + 1);
  if (c == std::string_view::npos) return false;
  if (header.substr(0, a) != kMagic || header.substr(a + 1, b - a - 1) != key) return false;
  uint64_t size = 0;
  const std::string_view size_text = header.substr(b + 1, c - b - 1);
  const auto r = std::from_chars(size_text.data(), size_text.data() + size_text.size(), size);
  if (r.ec != std::errc() || r.ptr != size_text.data() + size_text.size()) return false;
  if (blob.size() - nl - 1 != size) return false;
  const std::string_view sha = header.substr(c + 1);
  std::string_view body(blob.data() + nl + 1, size);
  if (Sha256Hex(body) != sha) return false;
  payload->assign(body.data(), body.size());
  return true;
}

// Reads a file and its (dev, inode) through one descriptor.
Status ReadWithIdentity(const std::string& path, std::string* out, struct stat* st, bool* exists) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) {
      *exists = false;
      return Status::Ok();
    }
    return IoError(path + ": cannot open cache entry: " + std::strerror(errno));
  }
  *exists = true;
  if (::fstat(fd, st) != 0) {
    const std::string err = std::strerror(errno);
    ::close(fd);
    return IoError(path + ": fstat failed: " + err);
  }
  out->clear();
  out->reserve(static_cast<size_t>(st->st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = std::strerror(errno);
      ::close(fd);
      return IoError(path + ": read failed: " + err);
    }
    if (n == 0) break;
    out->append(buf, static_cast<size_t>(n));
  }
  ::close(fd);
  return Status::Ok();
}

}  // namespace

ContentCache::ContentCache(std::string dir, uint64_t max_bytes) : dir_(std::move(dir)), max_bytes_(max_bytes) {}

ContentCache::~ContentCache() {
  if (hits_ + misses_ + evicted_ == 0) return;
  char when[32];
  const std::time_t now = std::time(nullptr);
  std::tm tm {};
  std::strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", gmtime_r(&now, &tm));
  const std::string line = std::string(when) + " pid=" + std::to_string(::getpid()) + " hits=" + std::to_string(hits_) +
                           " misses=" + std::to_string(misses_) + " corrupt=" + std::to_string(corrupt_) +
                           " evicted=" + std::to_string(evicted_) + " evicted_bytes=" + std::to_string(evicted_bytes_) + "\n";
  // One write(2) of a short line with O_APPEND: lines of concurrent processes do not interleave.
  const int fd = ::open((dir_ + "/" + kCacheAccessLog).c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;  // counters are informational; a read-only cache keeps none
  [[maybe_unused]] const ssize_t n = ::write(fd, line.data(), line.size());
  ::close(fd);
}

std::string ContentCache::PathFor(const std::string& key_hex) const {
  return dir_ + "/" + key_hex.substr(0, 2) + "/" + key_hex + ".blob";
}

Result<std::optional<std::string>> ContentCache::Get(const std::string& key_hex) {
  if (!ValidKey(key_hex)) return InvalidInput("cache key '" + key_hex + "' is not 16-128 lower-case hex digits");
  const std::string path = PathFor(key_hex);
  std::string blob;
  struct stat st {};
  bool exists = false;
  PB_RETURN_IF_ERROR(ReadWithIdentity(path, &blob, &st, &exists));
  if (!exists) {
    ++misses_;
    return std::optional<std::string>();
  }
  std::string payload;
  if (Verify(blob, key_hex, &payload)) {
    ++hits_;
    // Last access for eviction (cache_maintenance.h); a read-only cache keeps its old order.
    ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);
    return std::optional<std::string>(std::move(payload));
  }
  // Corrupt: remove it unless another writer has meanwhile renamed a fresh entry into place.
  ++corrupt_;
  ++misses_;
  struct stat now {};
  if (::stat(path.c_str(), &now) == 0 && now.st_ino == st.st_ino && now.st_dev == st.st_dev) {
    ::unlink(path.c_str());
  }
  return std::optional<std::string>();
}

Status ContentCache::Put(const std::string& key_hex, std::string_view bytes) {
  if (!ValidKey(key_hex)) return InvalidInput("cache key '" + key_hex + "' is not 16-128 lower-case hex digits");
  const std::string path = PathFor(key_hex);
  {
    // Immutable entries: keep a valid one (do not count this probe as a hit or miss).
    std::string blob, payload;
    struct stat st {};
    bool exists = false;
    if (ReadWithIdentity(path, &blob, &st, &exists).ok() && exists && Verify(blob, key_hex, &payload)) {
      return Status::Ok();
    }
  }
  PB_RETURN_IF_ERROR(EnsureTag());
  std::string blob = HeaderLine(key_hex, bytes.size(), Sha256Hex(bytes));
  blob.append(bytes.data(), bytes.size());
  PB_RETURN_IF_ERROR(WriteFileAtomic(path, blob));
  AccountWrite(blob.size(), path);
  return Status::Ok();
}

Status ContentCache::EnsureTag() {
  {
    std::lock_guard<std::mutex> lock(size_mutex_);
    if (tagged_) return Status::Ok();
  }
  const std::string tag = dir_ + "/" + kCacheTagFile;
  struct stat st {};
  if (::stat(tag.c_str(), &st) != 0) {
    PB_RETURN_IF_ERROR(WriteFileAtomic(tag,
                                       "Signature: 8a477f597d28d172789f06886806bc55\n"
                                       "# This file is a cache directory tag created by perceptbench (render cache).\n"
                                       "# For information about cache directory tags see https://bford.info/cachedir/\n"));
  }
  std::lock_guard<std::mutex> lock(size_mutex_);
  tagged_ = true;
  return Status::Ok();
}

void ContentCache::AccountWrite(uint64_t added, const std::string& path) {
  if (max_bytes_ == 0) return;
  std::lock_guard<std::mutex> lock(size_mutex_);
  estimated_bytes_ += added;
  written_since_walk_ += added;
  if (!measured_ || written_since_walk_ > max_bytes_ / 16) {
    auto listing = ListCacheEntries(dir_);
    if (listing.ok()) {
      estimated_bytes_ = listing->bytes;
      written_since_walk_ = 0;
      measured_ = true;
    }
  }
  if (estimated_bytes_ <= max_bytes_) return;
  PruneOptions prune;
  prune.max_bytes = max_bytes_ - max_bytes_ / 10;
  prune.wait_for_lock = false;  // another process is evicting: the next Put looks again
  prune.keep_path = path;
  // An eviction that fails (a folder turned unreadable) leaves the cache over its cap; the next Put
  // tries again, and the write that was asked for has succeeded, so it is not an error of this Put.
  const auto pruned = PruneCache(dir_, prune);
  if (!pruned.ok() || pruned->skipped_locked) return;
  evicted_ += pruned->removed;
  evicted_bytes_ += pruned->removed_bytes;
  estimated_bytes_ = pruned->kept_bytes;
  written_since_walk_ = 0;
}

}  // namespace perceptbench
