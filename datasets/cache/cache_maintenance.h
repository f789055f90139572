// Size accounting, eviction and statistics of a content cache directory (datasets/cache/content_cache.h).
//
// The last access of an entry is its file's mtime: ContentCache::Put writes it and every Get hit
// touches it, so sorting entries by mtime is least-recently-used order (file-system atime is not used:
// relatime and noatime mounts do not keep it). Eviction and pruning remove whole entries with unlink(2)
// only: a reader that already opened an entry reads it to the end (the inode lives until it is closed),
// a reader that opens it afterwards gets a miss, so no reader ever sees a torn entry. Temp files of
// writes in flight ("*.tmp.<pid>.<n>") are never removed by eviction, and folders are never removed (a
// writer may be creating its temp file in one). One evictor at a time per directory: <dir>/.lock (flock).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench {

/// Default size cap of a render cache: 4 GiB. Criterion: a bound a forgotten cache may take on any
/// disk this runs on (a few GB), far above the compressed working sets measured (README, Measured:
/// 4.7 MiB for the quick suite, 5.3 MiB for p01 Table I's 322 default-size 640x480 views), so runs
/// of the suite are served from the cache and eviction starts only with full-size runs or after many
/// configurations have accumulated.
inline constexpr uint64_t kDefaultCacheMaxBytes = uint64_t{4} << 30;
/// Environment variable that sets the cap of runs (a size, as ParseByteSize reads it).
inline constexpr const char* kCacheMaxEnv = "PERCEPTBENCH_CACHE_MAX";
/// File names inside a cache directory besides the <2 hex>/ entry folders.
inline constexpr const char* kCacheTagFile = "CACHEDIR.TAG";  // https://bford.info/cachedir/
inline constexpr const char* kCacheLockFile = ".lock";
inline constexpr const char* kCacheAccessLog = "access.log";  // one line of counters per closed cache

/// One entry: a regular file <dir>/<key[0:2]>/<key>.blob.
struct CacheEntry {
  std::string path;
  uint64_t bytes = 0;             // file size
  int64_t last_access_ns = 0;     // mtime, nanoseconds since the epoch (UTC)
  uint64_t device = 0, inode = 0;
};

struct CacheListing {
  std::vector<CacheEntry> entries;
  uint64_t bytes = 0;     // sum of the entries' sizes
  size_t temp_files = 0;  // writes in flight or left by killed writers
  uint64_t temp_bytes = 0;
};

/// Lists the entries of `dir` (a missing directory is an empty listing). IoError when a folder of
/// it cannot be read.
Result<CacheListing> ListCacheEntries(const std::string& dir);

/// Ok when `dir` is a content cache: it holds the CACHEDIR.TAG that ContentCache writes, or (a cache
/// made before the tag existed) only <2 hex> folders of *.blob files and the files named above.
/// InvalidInput naming the reason otherwise (absent, not a directory, foreign files).
Status CheckIsCacheDir(const std::string& dir);

struct PruneOptions {
  /// Remove least recently used entries until the entries total at most this many bytes.
  std::optional<uint64_t> max_bytes;
  /// Remove entries whose last access is older than this.
  std::optional<std::chrono::seconds> older_than;
  bool all = false;           // remove every entry
  bool wait_for_lock = true;  // false: return at once (skipped_locked) while another process evicts
  /// Temp files older than this whose writer is gone are removed too (nullopt: temp files are kept).
  std::optional<std::chrono::seconds> stale_temp_age;
  std::string keep_path;  // an entry never removed (the one a Put just wrote)
};

struct PruneResult {
  size_t removed = 0;
  uint64_t removed_bytes = 0;
  size_t kept = 0;
  uint64_t kept_bytes = 0;
  size_t removed_temp_files = 0;
  bool skipped_locked = false;  // another process held the lock (wait_for_lock false)
};

/// Applies `options` to `dir` under its lock: entries go oldest access first; an entry whose inode or
/// mtime changed since it was listed (rewritten or read meanwhile) is kept.
Result<PruneResult> PruneCache(const std::string& dir, const PruneOptions& options);

struct CacheStats {
  size_t entries = 0;
  uint64_t bytes = 0;
  /// By the payload's magic ("rendered_view" for view_codec payloads, "other" otherwise): entries, bytes.
  std::map<std::string, std::pair<size_t, uint64_t>> by_kind;
  int64_t oldest_access_ns = 0, newest_access_ns = 0;  // 0 when empty
  size_t temp_files = 0;
  uint64_t temp_bytes = 0;
  /// Sums over access.log (caches closed so far): lookups and what eviction removed.
  uint64_t hits = 0, misses = 0, corrupt = 0, evicted = 0, evicted_bytes = 0;
  size_t access_log_lines = 0;
};

/// Statistics of the cache `dir` (CheckIsCacheDir first; the caller decides).
Result<CacheStats> ReadCacheStats(const std::string& dir);

/// A size: a whole or decimal number with an optional suffix K, M, G or T, each a power of 1024,
/// optionally followed by "iB" or "B" ("4G", "500MiB", "1.5g", "123"). InvalidInput naming the text.
Result<uint64_t> ParseByteSize(std::string_view text);
/// An age: a whole number with a unit s, m, h, d or w ("30d", "12h"). InvalidInput naming the text.
Result<std::chrono::seconds> ParseAge(std::string_view text);
/// "1.23 GiB", "512 B": three significant digits, binary units.
std::string FormatBytes(uint64_t bytes);

}  // namespace perceptbench
