#include "datasets/core/data_files.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "datasets/core/sha256.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

struct CachedDigest {
  int64_t bytes = 0;
  fs::file_time_type mtime;
  std::string sha256;
};

struct DataFileState {
  std::mutex mu;
  std::set<std::string> read;                  // the log
  std::map<std::string, CachedDigest> digests;  // by absolute path
};

DataFileState& State() {
  static DataFileState* state = new DataFileState();  // never destroyed: loaders may run at exit
  return *state;
}

std::string Normal(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  return (ec ? fs::path(path) : absolute).lexically_normal().string();
}

}  // namespace

void RecordDataFileRead(const std::string& path) {
  if (path.empty()) return;
  const std::string normal = Normal(path);
  DataFileState& s = State();
  std::lock_guard<std::mutex> lock(s.mu);
  s.read.insert(normal);
}

std::vector<std::string> DataFilesRead() {
  DataFileState& s = State();
  std::lock_guard<std::mutex> lock(s.mu);
  return {s.read.begin(), s.read.end()};
}

void ResetDataFileLog() {
  DataFileState& s = State();
  std::lock_guard<std::mutex> lock(s.mu);
  s.read.clear();
}

Result<DataFileDigest> DigestDataFile(const std::string& path) {
  DataFileDigest d;
  d.path = Normal(path);
  std::error_code ec;
  const auto bytes = fs::file_size(d.path, ec);
  if (ec) return NotFound(d.path + ": cannot read its size: " + ec.message());
  const fs::file_time_type mtime = fs::last_write_time(d.path, ec);
  if (ec) return NotFound(d.path + ": cannot read its modification time: " + ec.message());
  d.bytes = static_cast<int64_t>(bytes);
  DataFileState& s = State();
  {
    std::lock_guard<std::mutex> lock(s.mu);
    const auto it = s.digests.find(d.path);
    if (it != s.digests.end() && it->second.bytes == d.bytes && it->second.mtime == mtime) {
      d.sha256 = it->second.sha256;
      return d;
    }
  }
  PB_ASSIGN_OR_RETURN(d.sha256, Sha256File(d.path));  // hashed outside the lock
  std::lock_guard<std::mutex> lock(s.mu);
  s.digests[d.path] = {d.bytes, mtime, d.sha256};
  return d;
}

}  // namespace perceptbench
