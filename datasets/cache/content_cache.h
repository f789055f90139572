// Content-addressed blob cache (reference/reliability.md G5, G6).
//
// Layout: <dir>/<key[0:2]>/<key>.blob. Each blob stores a header with its own key, payload size and
// the payload's SHA-256, then the payload. Get() verifies all three; a mismatch (truncated, bit-flipped,
// renamed file) is a miss and the bad file is removed, so the caller recomputes instead of reusing.
// Writes go through WriteFileAtomic (temp file, fsync, rename): a reader never sees a torn entry and
// concurrent writers of one key (threads or processes) leave one complete, valid entry. Entries are
// immutable: Put() of a key that already holds a valid entry leaves it alone.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench {

class ContentCache {
 public:
  /// `dir` is created on the first Put.
  explicit ContentCache(std::string dir);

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

 private:
  std::string dir_;
  std::atomic<uint64_t> hits_{0}, misses_{0}, corrupt_{0};
};

}  // namespace perceptbench
