#include "datasets/cache/content_cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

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

ContentCache::ContentCache(std::string dir) : dir_(std::move(dir)) {}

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
  std::string blob = HeaderLine(key_hex, bytes.size(), Sha256Hex(bytes));
  blob.append(bytes.data(), bytes.size());
  return WriteFileAtomic(path, blob);
}

}  // namespace perceptbench
