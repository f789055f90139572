// `perceptbench cache stats|prune` and the render cache's size cap of runs.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>

#include "datasets/cache/cache_maintenance.h"
#include "experiments/runner/commands.h"

namespace perceptbench::experiments {
namespace {

constexpr int kExitOk = 0, kExitFailed = 1, kExitBadInput = 2;

int Fail(const Status& s) {
  std::cerr << "error: " << s.message() << "\n";
  return s.code() == StatusCode::kInvalidInput ? kExitBadInput : kExitFailed;
}

std::string UtcTime(int64_t ns) {
  if (ns == 0) return "-";
  const std::time_t t = static_cast<std::time_t>(ns / 1000000000);
  std::tm tm {};
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S UTC", gmtime_r(&t, &tm));
  return buf;
}

void PrintStats(const std::string& dir, const CacheStats& s) {
  std::printf("cache %s\n", dir.c_str());
  std::printf("  entries        %zu\n", s.entries);
  std::printf("  size           %s (%llu bytes)\n", FormatBytes(s.bytes).c_str(), static_cast<unsigned long long>(s.bytes));
  for (const auto& [kind, count_bytes] : s.by_kind) {
    std::printf("    %-14s %zu entries, %s\n", kind.c_str(), count_bytes.first, FormatBytes(count_bytes.second).c_str());
  }
  std::printf("  last access    oldest %s, newest %s\n", UtcTime(s.oldest_access_ns).c_str(), UtcTime(s.newest_access_ns).c_str());
  if (s.temp_files > 0) std::printf("  temp files     %zu (%s): writes in flight or left by killed runs\n", s.temp_files, FormatBytes(s.temp_bytes).c_str());
  if (s.access_log_lines == 0) {
    std::printf("  lookups        none recorded\n");
  } else {
    const uint64_t lookups = s.hits + s.misses;
    std::printf("  lookups        %llu hits, %llu misses (%.1f %% hits; %llu corrupt entries recomputed) over %zu cache sessions\n",
                static_cast<unsigned long long>(s.hits), static_cast<unsigned long long>(s.misses),
                lookups ? 100.0 * s.hits / lookups : 0.0, static_cast<unsigned long long>(s.corrupt), s.access_log_lines);
    std::printf("  evicted        %llu entries, %s\n", static_cast<unsigned long long>(s.evicted), FormatBytes(s.evicted_bytes).c_str());
  }
  auto cap = CacheMaxBytes("");
  if (cap.ok()) {
    std::printf("  cap of runs    %s (%s)\n", *cap == 0 ? "unlimited" : FormatBytes(*cap).c_str(),
                std::getenv(kCacheMaxEnv) ? kCacheMaxEnv
                                          : ("default; --cache-max-size or " + std::string(kCacheMaxEnv) + " sets it").c_str());
  }
}

}  // namespace

Result<uint64_t> CacheMaxBytes(const std::string& flag) {
  const char* env = std::getenv(kCacheMaxEnv);
  const std::string text = !flag.empty() ? flag : (env != nullptr && *env != '\0') ? env : "";
  const std::string source = !flag.empty() ? "--cache-max-size" : kCacheMaxEnv;
  if (text.empty()) return kDefaultCacheMaxBytes;
  if (text == "unlimited") return uint64_t{0};
  auto bytes = ParseByteSize(text);
  if (!bytes.ok()) return bytes.status().WithContext(source);
  if (*bytes == 0) return InvalidInput(source + ": 0 would keep nothing; use --cache none to run without a cache");
  return bytes;
}

int CommandCache(const CliOptions& o) {
  const std::string dir = o.cache_command_dir;
  if (Status is_cache = CheckIsCacheDir(dir); !is_cache.ok()) return Fail(is_cache);
  if (o.cache_action == "stats") {
    auto stats = ReadCacheStats(dir);
    if (!stats.ok()) return Fail(stats.status());
    PrintStats(dir, *stats);
    return kExitOk;
  }
  PruneOptions prune;
  prune.all = o.cache_prune_all;
  prune.stale_temp_age = std::chrono::minutes(10);  // as a run's start-up sweep: older temp files have no live writer
  if (!o.cache_prune_max_size.empty()) {
    auto bytes = ParseByteSize(o.cache_prune_max_size);
    if (!bytes.ok()) return Fail(bytes.status().WithContext("--max-size"));
    prune.max_bytes = *bytes;
  }
  if (!o.cache_prune_older_than.empty()) {
    auto age = ParseAge(o.cache_prune_older_than);
    if (!age.ok()) return Fail(age.status().WithContext("--older-than"));
    prune.older_than = *age;
  }
  if (!prune.all && !prune.max_bytes && !prune.older_than) {  // no criterion: down to the cap runs keep
    auto cap = CacheMaxBytes("");
    if (!cap.ok()) return Fail(cap.status());
    if (*cap > 0) prune.max_bytes = *cap;
  }
  auto result = PruneCache(dir, prune);
  if (!result.ok()) return Fail(result.status());
  const std::string temps =
      result->removed_temp_files ? " and " + std::to_string(result->removed_temp_files) + " stale temp files" : "";
  std::printf("cache %s: removed %zu entries (%s)%s, kept %zu entries (%s)\n", dir.c_str(), result->removed,
              FormatBytes(result->removed_bytes).c_str(), temps.c_str(), result->kept, FormatBytes(result->kept_bytes).c_str());
  return kExitOk;
}

}  // namespace perceptbench::experiments
