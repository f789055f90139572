// Content-addressed blob cache (reference/reliability.md G5, G6).
//
// Layout: <dir>/<key[0:2]>/<key>.blob. Each blob stores a header with its own key, payload size and
// the payload's SHA-256, then the payload. Get() verifies all three; a mismatch (truncated, bit-flipped,
// renamed file) is a miss and the bad file is removed, so the caller recomputes instead of reusing.
// Writes go through WriteFileAtomic (temp file, fsync, rename): a reader never sees a torn entry and
// concurrent writers of one key (threads or processes) leave one complete, valid entry. Entries are
// immutable: Put() of a key that already holds a valid entry leaves it alone.
//
// Size cap (datasets/cache/cache_maintenance.h): with `max_bytes` > 0 a Put that takes the cache past
// the cap evicts least recently used entries (last access = mtime, touched on every hit) down to 90 % of
// the cap, so eviction runs once per tenth of the cap written rather than on every Put. The total is
// re-measured by a directory walk every cap/16 bytes this instance writes, which bounds the overshoot
// from other processes sharing the directory to about cap/16 per process. A removed entry is a miss.
// The directory carries a CACHEDIR.TAG (backup tools skip it; `perceptbench cache` recognises it), and
// each instance appends its counters to <dir>/access.log when it is destroyed.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench {

class ContentCache {
 public:
  /// `dir` is created on the first Put. `max_bytes`: the size cap of the entries, 0 = unbounded.
  explicit ContentCache(std::string dir, uint64_t max_bytes = 0);
  /// Appends this instance's counters to <dir>/access.log when it looked anything up or evicted.
  ~ContentCache();
  ContentCache(const ContentCache&) = delete;
  ContentCache& operator=(const ContentCache&) = delete;

  /// The payload stored under `key_hex`, or nullopt on a miss (absent or failed verification).
  /// Errors: InvalidInput for a malformed key (not 16-128 lower-case hex digits), IoError when the
  /// entry exists but cannot be read.
  Result<std::optional<std::string>> Get(const std::string& key_hex);
  /// Stores `bytes` under `key_hex` atomically (no-op when a valid entry exists).
  Status Put(const std::string& key_hex, std::string_view bytes);

  const std::string& dir() const { return dir_; }
  /// Path of the blob for a key (whether or not it exists).
  std::string PathFor(const std::string& key_hex) const;

  /// Counters since construction (thread-safe).
  uint64_t hits() const { return hits_; }
  uint64_t misses() const { return misses_; }
  uint64_t corrupt() const { return corrupt_; }  // misses caused by a failed verification
  uint64_t evicted() const { return evicted_; }  // entries this instance's evictions removed
  uint64_t max_bytes() const { return max_bytes_; }

 private:
  // After a write of `added` bytes to `path`: updates the size estimate and evicts past the cap.
  void AccountWrite(uint64_t added, const std::string& path);
  Status EnsureTag();

  std::string dir_;
  uint64_t max_bytes_ = 0;
  std::atomic<uint64_t> hits_{0}, misses_{0}, corrupt_{0}, evicted_{0}, evicted_bytes_{0};
  std::mutex size_mutex_;  // guards the size estimate below and serialises this instance's evictions
  bool measured_ = false, tagged_ = false;
  uint64_t estimated_bytes_ = 0;   // the entries' total at the last walk plus this instance's writes since
  uint64_t written_since_walk_ = 0;
};

}  // namespace perceptbench
