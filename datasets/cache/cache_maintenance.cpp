#include "datasets/cache/cache_maintenance.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace perceptbench {
namespace {

bool IsHex(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

bool IsEntryFolder(std::string_view name) { return name.size() == 2 && IsHex(name); }

// "<key>.blob" with a key of 16-128 lower-case hex digits (ContentCache's keys).
bool IsEntryFile(std::string_view name) {
  constexpr std::string_view kExt = ".blob";
  if (name.size() <= kExt.size() || name.substr(name.size() - kExt.size()) != kExt) return false;
  const std::string_view key = name.substr(0, name.size() - kExt.size());
  return key.size() >= 16 && key.size() <= 128 && IsHex(key);
}

// WriteFileAtomic's temp names: "<target>.tmp.<pid>.<n>"; the writer's pid, or 0.
pid_t TempWriter(std::string_view name) {
  const size_t at = name.find(".tmp.");
  if (at == std::string_view::npos) return 0;
  const std::string rest(name.substr(at + 5));
  return static_cast<pid_t>(std::strtol(rest.c_str(), nullptr, 10));
}

int64_t MtimeNs(const struct stat& st) { return int64_t{st.st_mtim.tv_sec} * 1000000000 + st.st_mtim.tv_nsec; }

std::vector<std::string> ListNames(const std::string& dir, Status* error) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) {
    if (errno != ENOENT) *error = IoError(dir + ": cannot list cache folder: " + std::strerror(errno));
    return names;
  }
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

// Holds <dir>/.lock (flock, released on destruction).
class DirLock {
 public:
  DirLock(const std::string& dir, bool wait) {
    fd_ = ::open((dir + "/" + kCacheLockFile).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      error_ = IoError(dir + "/" + kCacheLockFile + ": cannot open the cache lock: " + std::strerror(errno));
      return;
    }
    while (::flock(fd_, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0) {
      if (errno == EINTR) continue;
      if (errno != EWOULDBLOCK) error_ = IoError(dir + "/" + kCacheLockFile + ": flock failed: " + std::strerror(errno));
      ::close(fd_);
      fd_ = -1;
      return;
    }
  }
  ~DirLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool held() const { return fd_ >= 0; }
  const Status& error() const { return error_; }

 private:
  int fd_ = -1;
  Status error_;
};

// Removes `e` when its file is still the one listed (same inode, not touched since).
bool RemoveIfUnchanged(const CacheEntry& e) {
  struct stat st {};
  if (::lstat(e.path.c_str(), &st) != 0) return false;
  if (st.st_ino != e.inode || st.st_dev != e.device || MtimeNs(st) != e.last_access_ns) return false;
  return ::unlink(e.path.c_str()) == 0;
}

size_t RemoveStaleTemps(const std::string& dir, std::chrono::seconds min_age) {
  Status ignored;
  size_t removed = 0;
  const auto now_s = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch()).count();
  for (const std::string& folder : ListNames(dir, &ignored)) {
    if (!IsEntryFolder(folder)) continue;
    for (const std::string& name : ListNames(dir + "/" + folder, &ignored)) {
      const pid_t pid = TempWriter(name);
      if (pid <= 0) continue;
      if (pid == ::getpid() || !(::kill(pid, 0) != 0 && errno == ESRCH)) continue;  // a live writer
      const std::string path = dir + "/" + folder + "/" + name;
      struct stat st {};
      if (::lstat(path.c_str(), &st) != 0 || now_s - st.st_mtim.tv_sec < min_age.count()) continue;
      if (::unlink(path.c_str()) == 0) ++removed;
    }
  }
  return removed;
}

// The payload kind of an entry from its first bytes: the header line, then the payload's magic.
std::string EntryKind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(640, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  const size_t nl = head.find('\n');
  if (nl != std::string::npos && head.compare(nl + 1, 4, "PBRV") == 0) return "rendered_view";
  return "other";
}

void ReadAccessLog(const std::string& dir, CacheStats* s) {
  std::ifstream in(dir + "/" + kCacheAccessLog);
  std::string line;
  while (std::getline(in, line)) {
    // "<utc time> pid=<pid> hits=<n> misses=<n> corrupt=<n> evicted=<n> evicted_bytes=<n>"
    std::istringstream fields(line);
    std::string field;
    bool any = false;
    while (fields >> field) {
      const size_t eq = field.find('=');
      if (eq == std::string::npos) continue;
      const std::string name = field.substr(0, eq);
      const uint64_t value = std::strtoull(field.c_str() + eq + 1, nullptr, 10);
      uint64_t* target = name == "hits" ? &s->hits : name == "misses" ? &s->misses : name == "corrupt" ? &s->corrupt
                       : name == "evicted" ? &s->evicted : name == "evicted_bytes" ? &s->evicted_bytes : nullptr;
      if (target != nullptr) {
        *target += value;
        any = true;
      }
    }
    if (any) ++s->access_log_lines;
  }
}

}  // namespace

Result<CacheListing> ListCacheEntries(const std::string& dir) {
  CacheListing out;
  Status error;
  for (const std::string& folder : ListNames(dir, &error)) {
    if (!IsEntryFolder(folder)) continue;
    const std::string sub = dir + "/" + folder;
    for (const std::string& name : ListNames(sub, &error)) {
      const std::string path = sub + "/" + name;
      struct stat st {};
      if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;  // removed meanwhile, or foreign
      if (TempWriter(name) > 0) {
        ++out.temp_files;
        out.temp_bytes += static_cast<uint64_t>(st.st_size);
      } else if (IsEntryFile(name)) {
        out.entries.push_back({path, static_cast<uint64_t>(st.st_size), MtimeNs(st), static_cast<uint64_t>(st.st_dev),
                               static_cast<uint64_t>(st.st_ino)});
        out.bytes += static_cast<uint64_t>(st.st_size);
      }
    }
  }
  PB_RETURN_IF_ERROR(error);
  return out;
}

Status CheckIsCacheDir(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) return InvalidInput(dir + ": no such cache directory");
  if (!S_ISDIR(st.st_mode)) return InvalidInput(dir + ": not a directory");
  std::ifstream tag(dir + "/" + kCacheTagFile);
  std::string first, second;
  if (tag && std::getline(tag, first) && std::getline(tag, second) &&
      first.rfind("Signature: 8a477f597d28d172789f06886806bc55", 0) == 0 && second.find("perceptbench") != std::string::npos) {
    return Status::Ok();
  }
  Status error;
  bool any_blob = false;
  for (const std::string& name : ListNames(dir, &error)) {
    if (name == kCacheLockFile || name == kCacheAccessLog || TempWriter(name) > 0) continue;
    if (!IsEntryFolder(name)) {
      return InvalidInput(dir + ": not a perceptbench cache (no " + std::string(kCacheTagFile) + ", and '" + name +
                          "' is not a cache entry folder)");
    }
    for (const std::string& file : ListNames(dir + "/" + name, &error)) {
      if (IsEntryFile(file)) {
        any_blob = true;
      } else if (TempWriter(file) <= 0) {
        return InvalidInput(dir + ": not a perceptbench cache ('" + name + "/" + file + "' is not a cache entry)");
      }
    }
  }
  PB_RETURN_IF_ERROR(error);
  if (!any_blob) return InvalidInput(dir + ": not a perceptbench cache (no " + std::string(kCacheTagFile) + ", no entries)");
  return Status::Ok();
}

Result<PruneResult> PruneCache(const std::string& dir, const PruneOptions& options) {
  PruneResult out;
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) return out;  // no cache yet: nothing to prune
  const DirLock lock(dir, options.wait_for_lock);
  PB_RETURN_IF_ERROR(lock.error());
  if (!lock.held()) {
    out.skipped_locked = true;
    return out;
  }
  PB_ASSIGN_OR_RETURN(CacheListing listing, ListCacheEntries(dir));
  std::vector<CacheEntry>& entries = listing.entries;
  std::sort(entries.begin(), entries.end(), [](const CacheEntry& a, const CacheEntry& b) {
    return a.last_access_ns != b.last_access_ns ? a.last_access_ns < b.last_access_ns : a.path < b.path;
  });
  const int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::system_clock::now().time_since_epoch()).count();
  uint64_t total = listing.bytes;
  for (const CacheEntry& e : entries) {
    const bool too_old = options.older_than &&
                         now_ns - e.last_access_ns > std::chrono::duration_cast<std::chrono::nanoseconds>(*options.older_than).count();
    const bool over = options.max_bytes && total > *options.max_bytes;
    if ((options.all || too_old || over) && e.path != options.keep_path && RemoveIfUnchanged(e)) {
      ++out.removed;
      out.removed_bytes += e.bytes;
      total -= e.bytes;
    } else {
      ++out.kept;
      out.kept_bytes += e.bytes;
    }
  }
  if (options.stale_temp_age) out.removed_temp_files = RemoveStaleTemps(dir, *options.stale_temp_age);
  return out;
}

Result<CacheStats> ReadCacheStats(const std::string& dir) {
  CacheStats s;
  PB_ASSIGN_OR_RETURN(const CacheListing listing, ListCacheEntries(dir));
  s.entries = listing.entries.size();
  s.bytes = listing.bytes;
  s.temp_files = listing.temp_files;
  s.temp_bytes = listing.temp_bytes;
  for (const CacheEntry& e : listing.entries) {
    auto& [count, bytes] = s.by_kind[EntryKind(e.path)];
    ++count;
    bytes += e.bytes;
    if (s.oldest_access_ns == 0 || e.last_access_ns < s.oldest_access_ns) s.oldest_access_ns = e.last_access_ns;
    s.newest_access_ns = std::max(s.newest_access_ns, e.last_access_ns);
  }
  ReadAccessLog(dir, &s);
  return s;
}

Result<uint64_t> ParseByteSize(std::string_view text) {
  const std::string t(text);
  auto bad = [&] {
    return InvalidInput("size '" + t + "': expected a number with an optional K, M, G or T suffix (powers of 1024), e.g. 4G");
  };
  const size_t number_end = t.find_first_not_of("0123456789.");
  const std::string number = t.substr(0, number_end);
  if (number.empty() || number == "." || std::count(number.begin(), number.end(), '.') > 1) return bad();
  const double value = std::strtod(number.c_str(), nullptr);
  std::string suffix = number_end == std::string::npos ? "" : t.substr(number_end);
  for (char& c : suffix) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (suffix.size() == 3 && suffix.substr(1) == "IB") suffix.resize(1);
  else if (suffix.size() == 2 && suffix[1] == 'B') suffix.resize(1);
  else if (suffix == "B") suffix.clear();
  static const std::map<std::string, int> kShift = {{"", 0}, {"K", 10}, {"M", 20}, {"G", 30}, {"T", 40}};
  const auto it = kShift.find(suffix);
  if (it == kShift.end()) return bad();
  const double bytes = std::ldexp(value, it->second);
  if (bytes >= 18446744073709551615.0) return bad();
  return static_cast<uint64_t>(std::llround(bytes));
}

Result<std::chrono::seconds> ParseAge(std::string_view text) {
  const std::string t(text);
  static const std::map<char, int64_t> kUnit = {{'s', 1}, {'m', 60}, {'h', 3600}, {'d', 86400}, {'w', 604800}};
  const bool digits = t.size() >= 2 && std::all_of(t.begin(), t.end() - 1, [](char c) { return c >= '0' && c <= '9'; });
  const auto unit = t.empty() ? kUnit.end() : kUnit.find(t.back());
  if (!digits || unit == kUnit.end() || t.size() > 12) {
    return InvalidInput("age '" + t + "': expected a whole number with a unit s, m, h, d or w, e.g. 30d");
  }
  return std::chrono::seconds(std::stoll(t.substr(0, t.size() - 1)) * unit->second);
}

std::string FormatBytes(uint64_t bytes) {
  static const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024 && u < 5) {
    v /= 1024;
    ++u;
  }
  char buf[32];
  if (u == 0) std::snprintf(buf, sizeof(buf), "%llu B", static_cast<unsigned long long>(bytes));
  else std::snprintf(buf, sizeof(buf), v >= 100 ? "%.0f %s" : v >= 10 ? "%.1f %s" : "%.2f %s", v, kUnits[u]);
  return buf;
}

}  // namespace perceptbench
