#include "experiments/runner/data_provenance.h"

#include <filesystem>
#include <string>

#include "datasets/core/data_files.h"
#include "datasets/core/data_root.h"
#include "datasets/core/sha256.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

/// `path` relative to `root` when it lies under it, else unchanged.
std::string UnderRoot(const std::string& path, const std::string& root) {
  if (root.empty()) return path;
  const fs::path rel = fs::path(path).lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return path;
  return rel.generic_string();
}

}  // namespace

nlohmann::json CollectDataProvenance() {
  const auto found = FindDataRoot();
  const std::string root = found.ok() ? fs::path(*found).lexically_normal().string() : "";
  nlohmann::json files = nlohmann::json::array();
  Sha256Builder hash;
  long long total = 0;
  for (const std::string& path : DataFilesRead()) {
    nlohmann::json f;
    f["path"] = UnderRoot(path, root);
    hash.Add(f["path"].get<std::string>());
    const auto digest = DigestDataFile(path);
    if (digest.ok()) {
      f["bytes"] = digest->bytes;
      f["sha256"] = digest->sha256;
      total += digest->bytes;
      hash.Add(static_cast<long long>(digest->bytes)).Add(digest->sha256);
    } else {
      f["error"] = digest.status().message();
      hash.Add(std::string_view("unreadable"));
    }
    files.push_back(std::move(f));
  }
  nlohmann::json data;
  data["root"] = root;
  data["file_count"] = files.size();
  data["bytes"] = total;
  data["hash"] = hash.Hex();
  data["files"] = std::move(files);
  return data;
}

}  // namespace perceptbench::experiments
