#include "experiments/runner/catalog.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

namespace perceptbench::experiments {
namespace fs = std::filesystem;

std::vector<CatalogEntry> ListExperiments(const std::string& experiments_dir) {
  std::vector<CatalogEntry> out;
  std::error_code ec;
  for (const auto& folder : fs::directory_iterator(experiments_dir, ec)) {
    if (!folder.is_directory() || folder.path().filename() == "baselines") continue;
    for (const auto& f : fs::directory_iterator(folder.path(), ec)) {
      if (f.path().extension() != ".yaml") continue;
      CatalogEntry e;
      e.path = fs::absolute(f.path()).lexically_normal().string();
      try {
        const YAML::Node doc = YAML::LoadFile(e.path);
        e.id = doc["id"] ? doc["id"].as<std::string>() : "";
        e.title = doc["title"] ? doc["title"].as<std::string>() : "";
        e.suite = doc["suite"] ? doc["suite"].as<std::string>() : "default";
      } catch (const YAML::Exception& err) {
        e.title = std::string("(unreadable: ") + err.what() + ")";
      }
      out.push_back(std::move(e));
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

std::vector<CatalogEntry> SuiteExperiments(const std::vector<CatalogEntry>& entries, const std::string& suite) {
  std::vector<CatalogEntry> out;
  for (const auto& e : entries) {
    if (suite == "nightly" || e.suite != "nightly") out.push_back(e);
  }
  return out;
}

Result<std::string> ResolveExperiment(const std::string& name, const std::string& experiments_dir) {
  if (fs::is_regular_file(name)) return fs::absolute(name).lexically_normal().string();
  const auto entries = ListExperiments(experiments_dir);
  for (const auto& e : entries) {
    const fs::path p(e.path);
    const std::string stem = p.parent_path().filename().string() + "/" + p.stem().string();
    if (e.id == name || stem == name) return e.path;
  }
  std::string valid;
  for (const auto& e : entries) valid += (valid.empty() ? "" : ", ") + e.id;
  return NotFound(name + ": not a file and not a known experiment id (known ids: " + valid +
                  "; `perceptbench list experiments` describes them)");
}

}  // namespace perceptbench::experiments
