// run.json, the manifest of a run folder (an experiment folder or a shard folder): what a merge needs
// to re-plan and check a shard, and whether the run completed. Written when a run starts (complete:
// false) and again when its last trial is stored (complete: true).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::experiments {

struct RunManifest {
  std::string id;           // the experiment id (snake_case, at most 100 characters: it names a folder)
  std::string spec_file;    // absolute path of the experiment file
  bool quick = false;
  uint64_t seed = 0;
  std::string config_hash;  // ExperimentSpec::config_hash
  std::string git_commit;
  bool git_dirty = false;
  int shard_index = 0;      // 0 <= shard_index < shard_count
  int shard_count = 1;
  std::vector<std::string> trial_ids;  // the shard's trials, in plan order
  bool complete = false;
};

/// The manifest as JSON text (sorted keys, one per line).
std::string RunManifestJson(const RunManifest& manifest);

/// Parses run.json text; `source` (its path) starts every error message ("<source>: corrupt
/// manifest: ..."): a missing key, a value of another type, an id that is not a folder name, a shard
/// outside 0 <= index < count, or a repeated trial id.
Result<RunManifest> ParseRunManifest(const std::string& text, const std::string& source);

}  // namespace perceptbench::experiments
