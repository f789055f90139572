#include "experiments/runner/run_manifest.h"

#include <nlohmann/json.hpp>
#include <set>

namespace perceptbench::experiments {
using nlohmann::json;

namespace {

// An experiment id as experiment files allow it (experiments/spec/experiment_spec.cpp): it names the
// merged experiment's folder, so anything else (a path, "..") is refused.
bool IsExperimentId(const std::string& id) {
  constexpr size_t kMaxIdLength = 100;
  if (id.empty() || id.size() > kMaxIdLength || id[0] == '_') return false;
  for (char c : id) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

}  // namespace

std::string RunManifestJson(const RunManifest& m) {
  const json j = {{"id", m.id},
                  {"spec_file", m.spec_file},
                  {"quick", m.quick},
                  {"seed", m.seed},
                  {"config_hash", m.config_hash},
                  {"git_commit", m.git_commit},
                  {"git_dirty", m.git_dirty},
                  {"shard", {{"index", m.shard_index}, {"count", m.shard_count}}},
                  {"trial_ids", m.trial_ids},
                  {"complete", m.complete}};
  return j.dump(1);
}

Result<RunManifest> ParseRunManifest(const std::string& text, const std::string& source) {
  auto corrupt = [&](const std::string& why) { return InvalidInput(source + ": corrupt manifest: " + why); };
  RunManifest m;
  try {
    // Every key a merge reads, with its type: a manifest that lacks one or has another type is corrupt
    // input, never an exception escaping the merge.
    const json j = json::parse(text);
    m.id = j.at("id").get<std::string>();
    m.spec_file = j.at("spec_file").get<std::string>();
    m.quick = j.at("quick").get<bool>();
    m.seed = j.at("seed").get<uint64_t>();
    m.config_hash = j.at("config_hash").get<std::string>();
    m.git_commit = j.at("git_commit").get<std::string>();
    if (j.contains("git_dirty")) m.git_dirty = j.at("git_dirty").get<bool>();
    m.shard_index = j.at("shard").at("index").get<int>();
    m.shard_count = j.at("shard").at("count").get<int>();
    m.trial_ids = j.at("trial_ids").get<std::vector<std::string>>();
    m.complete = j.at("complete").get<bool>();
  } catch (const json::exception& e) {
    return corrupt(e.what());
  }
  if (!IsExperimentId(m.id)) return corrupt("id '" + m.id.substr(0, 120) + "' is not an experiment id ([a-z0-9_]+)");
  if (m.shard_count < 1 || m.shard_index < 0 || m.shard_index >= m.shard_count) {
    return corrupt("shard " + std::to_string(m.shard_index) + "/" + std::to_string(m.shard_count) +
                   " is not 0 <= index < count");
  }
  std::set<std::string> seen;
  for (const auto& id : m.trial_ids) {
    if (!seen.insert(id).second) return corrupt("trial '" + id.substr(0, 120) + "' is listed twice");
  }
  return m;
}

}  // namespace perceptbench::experiments
