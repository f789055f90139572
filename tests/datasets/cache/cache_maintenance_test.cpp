#include "datasets/cache/cache_maintenance.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "datasets/cache/content_cache.h"
#include "datasets/cache/view_codec.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

std::string MaintenanceKey(int i) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016x", i);
  return std::string(48, 'a') + buf;
}

// Entry i's payload: its bytes depend on i, so a reader can tell a whole, right entry from any other.
std::string MaintenancePayload(int i, size_t size) {
  std::string p(size, '\0');
  for (size_t k = 0; k < size; ++k) p[k] = static_cast<char>((k * 131 + static_cast<size_t>(i) * 7) >> 3);
  return p;
}

// Sets a file's mtime to `seconds_ago` before now.
void SetAge(const std::string& path, int seconds_ago) {
  struct timespec times[2];
  clock_gettime(CLOCK_REALTIME, &times[0]);
  times[0].tv_sec -= seconds_ago;
  times[1] = times[0];
  ASSERT_EQ(::utimensat(AT_FDCWD, path.c_str(), times, 0), 0);
}

TEST(CacheMaintenanceTest, ParsesSizesAndAgesAndRejectsBadOnes) {
  EXPECT_EQ(ParseByteSize("123").value(), 123u);
  EXPECT_EQ(ParseByteSize("4G").value(), uint64_t{4} << 30);
  EXPECT_EQ(ParseByteSize("2GiB").value(), uint64_t{2} << 30);
  EXPECT_EQ(ParseByteSize("500mb").value(), uint64_t{500} << 20);
  EXPECT_EQ(ParseByteSize("1.5K").value(), 1536u);
  EXPECT_EQ(ParseByteSize("0").value(), 0u);
  for (const char* bad : {"", "G", "-1G", "4X", "4 G", "0x10", "1e3", "1.2.3M", "99999999999T", "2IB"}) {
    auto r = ParseByteSize(bad);
    EXPECT_FALSE(r.ok()) << "'" << bad << "'";
    if (!r.ok()) {
      EXPECT_NE(r.status().message().find("'" + std::string(bad) + "'"), std::string::npos);
    }
  }
  EXPECT_EQ(ParseAge("30d").value(), std::chrono::hours(24 * 30));
  EXPECT_EQ(ParseAge("90s").value(), std::chrono::seconds(90));
  EXPECT_EQ(ParseAge("2w").value(), std::chrono::hours(24 * 14));
  for (const char* bad : {"", "d", "30", "3.5h", "-1d", "10y"}) EXPECT_FALSE(ParseAge(bad).ok()) << bad;
  EXPECT_EQ(FormatBytes(512), "512 B");
  EXPECT_EQ(FormatBytes(uint64_t{3} << 30), "3.00 GiB");
}

TEST(CacheMaintenanceTest, StatsEqualADirectoryWalk) {
  const fs::path d = test_support::FreshTempDir("cache_stats");
  {
    ContentCache cache(d.string());
    RenderedView view;
    view.depth = DepthImage(8, 6, 1, 0.7f);
    ASSERT_TRUE(cache.Put(MaintenanceKey(0), SerializeRenderedView(view)).ok());
    for (int i = 1; i < 6; ++i) ASSERT_TRUE(cache.Put(MaintenanceKey(i), MaintenancePayload(i, 1000 + 10 * i)).ok());
    for (int i = 0; i < 4; ++i) (void)cache.Get(MaintenanceKey(i));  // 4 hits
    (void)cache.Get(MaintenanceKey(99));                              // 1 miss
  }
  ContentCache second(d.string());
  (void)second.Get(MaintenanceKey(98));  // 1 more miss, logged when `second` is destroyed below
  {
    ContentCache closing(d.string());
    (void)closing.Get(MaintenanceKey(5));
  }
  ASSERT_TRUE(CheckIsCacheDir(d.string()).ok());
  const CacheStats s = ReadCacheStats(d.string()).value();
  size_t entries = 0;
  uint64_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    if (e.is_regular_file() && e.path().extension() == ".blob") {
      ++entries;
      bytes += e.file_size();
    }
  }
  EXPECT_EQ(s.entries, entries);
  EXPECT_EQ(entries, 6u);
  EXPECT_EQ(s.bytes, bytes);
  ASSERT_EQ(s.by_kind.count("rendered_view"), 1u);
  EXPECT_EQ(s.by_kind.at("rendered_view").first, 1u);
  EXPECT_EQ(s.by_kind.at("other").first, 5u);
  EXPECT_EQ(s.by_kind.at("rendered_view").second + s.by_kind.at("other").second, bytes);
  EXPECT_EQ(s.hits, 5u);
  EXPECT_EQ(s.misses, 1u);  // `second` is still open: its miss is not logged yet
  EXPECT_EQ(s.access_log_lines, 2u);
  EXPECT_GT(s.oldest_access_ns, 0);
  EXPECT_LE(s.oldest_access_ns, s.newest_access_ns);
  fs::remove_all(d);
}

TEST(CacheMaintenanceTest, PruneByAgeAndSizeAndToZeroLeavesAWorkingCache) {
  const fs::path d = test_support::FreshTempDir("cache_prune");
  ContentCache cache(d.string());
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(cache.Put(MaintenanceKey(i), MaintenancePayload(i, 4000)).ok());
    SetAge(cache.PathFor(MaintenanceKey(i)), 3600 * (10 - i));  // entry 0 is the oldest (10 h)
  }
  PruneOptions by_age;
  by_age.older_than = std::chrono::hours(7) + std::chrono::minutes(30);
  PruneResult r = PruneCache(d.string(), by_age).value();
  EXPECT_EQ(r.removed, 3u);  // 10 h, 9 h, 8 h
  EXPECT_EQ(r.kept, 7u);
  EXPECT_FALSE(fs::exists(cache.PathFor(MaintenanceKey(2))));
  EXPECT_TRUE(fs::exists(cache.PathFor(MaintenanceKey(3))));

  PruneOptions by_size;
  by_size.max_bytes = ReadCacheStats(d.string())->bytes / 2;
  r = PruneCache(d.string(), by_size).value();
  EXPECT_LE(r.kept_bytes, *by_size.max_bytes);
  EXPECT_EQ(r.kept, 3u);  // 7 equal entries, at most half the bytes: the 3 most recent
  EXPECT_TRUE(fs::exists(cache.PathFor(MaintenanceKey(9))));
  EXPECT_FALSE(fs::exists(cache.PathFor(MaintenanceKey(6))));

  PruneOptions to_zero;
  to_zero.max_bytes = 0;
  r = PruneCache(d.string(), to_zero).value();
  EXPECT_EQ(r.kept, 0u);
  EXPECT_EQ(ReadCacheStats(d.string())->entries, 0u);
  ASSERT_TRUE(CheckIsCacheDir(d.string()).ok()) << "an emptied cache is still a cache";
  ASSERT_TRUE(cache.Put(MaintenanceKey(3), MaintenancePayload(3, 4000)).ok());
  EXPECT_EQ(**cache.Get(MaintenanceKey(3)), MaintenancePayload(3, 4000));
  fs::remove_all(d);
}

TEST(CacheMaintenanceTest, PruneNeverRemovesAWriteInFlight) {
  const fs::path d = test_support::FreshTempDir("cache_inflight");
  ContentCache cache(d.string());
  ASSERT_TRUE(cache.Put(MaintenanceKey(1), "done").ok());
  // A write in flight of this (live) process, and one a killed writer left an hour ago.
  const std::string live = cache.PathFor(MaintenanceKey(2)) + ".tmp." + std::to_string(::getpid()) + ".0";
  const std::string dead = cache.PathFor(MaintenanceKey(3)) + ".tmp.999999999.0";
  for (const std::string& p : {live, dead}) {
    std::ofstream(p) << "partial";
    SetAge(p, 3600);
  }
  PruneOptions all;
  all.all = true;
  all.stale_temp_age = std::chrono::minutes(10);
  const PruneResult r = PruneCache(d.string(), all).value();
  EXPECT_EQ(r.removed, 1u);
  EXPECT_EQ(r.removed_temp_files, 1u);
  EXPECT_TRUE(fs::exists(live)) << "a live writer's temp file was removed";
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_EQ(ReadCacheStats(d.string())->temp_files, 1u);
  fs::remove_all(d);
}

TEST(CacheMaintenanceTest, ForeignDirectoriesAreNotCaches) {
  const fs::path d = test_support::FreshTempDir("cache_foreign");
  EXPECT_FALSE(CheckIsCacheDir((d / "absent").string()).ok());
  EXPECT_FALSE(CheckIsCacheDir(d.string()).ok()) << "an empty folder is not a cache";
  std::ofstream(d / "notes.txt") << "mine";
  const Status s = CheckIsCacheDir(d.string());
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("notes.txt"), std::string::npos) << s.message();
  EXPECT_FALSE(CheckIsCacheDir((d / "notes.txt").string()).ok());
  // A cache made before CACHEDIR.TAG existed: entry folders of blobs only.
  const fs::path legacy = d / "legacy";
  fs::create_directories(legacy / "ab");
  std::ofstream(legacy / "ab" / (std::string(64, 'b') + ".blob")) << "x";
  EXPECT_TRUE(CheckIsCacheDir(legacy.string()).ok());
  fs::remove_all(d);
}

// Two processes put and get 40 entries (each Get checked against the entry's own bytes) while this
// process prunes the same folder to a few entries and to nothing, again and again.
TEST(CacheMaintenanceTest, ConcurrentPutsAndGetsDuringPrunesNeverReadATornEntry) {
  const fs::path d = test_support::FreshTempDir("cache_prune_race");
  constexpr int kKeys = 40;
  constexpr size_t kSize = 64 * 1024;
  pid_t kids[2];
  for (int k = 0; k < 2; ++k) {
    kids[k] = ::fork();
    ASSERT_GE(kids[k], 0);
    if (kids[k] == 0) {
      ContentCache cache(d.string(), /*max_bytes=*/kKeys * kSize / 2);  // its own evictions race too
      int bad = 0;
      for (int round = 0; round < 300; ++round) {
        const int i = (round * 7 + k * 13) % kKeys;
        if (!cache.Put(MaintenanceKey(i), MaintenancePayload(i, kSize)).ok()) ++bad;
        const int j = (round * 11 + k) % kKeys;
        auto got = cache.Get(MaintenanceKey(j));
        if (!got.ok()) ++bad;
        else if (got->has_value() && **got != MaintenancePayload(j, kSize)) ++bad;
      }
      ::_exit(bad == 0 && cache.corrupt() == 0 ? 0 : 1);
    }
  }
  int status[2] = {-1, -1};
  bool done[2] = {false, false};
  int prunes = 0;
  while (!(done[0] && done[1])) {
    PruneOptions o;
    if (prunes++ % 2) o.all = true;
    else o.max_bytes = 4 * kSize;
    ASSERT_TRUE(PruneCache(d.string(), o).ok());
    for (int k = 0; k < 2; ++k) {
      if (!done[k] && ::waitpid(kids[k], &status[k], WNOHANG) == kids[k]) done[k] = true;
    }
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(WIFEXITED(status[k]) && WEXITSTATUS(status[k]) == 0) << "process " << k << " read a bad entry";
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace perceptbench
