// Per-trial artifacts (a picture, a trajectory, a mesh): one folder per trial under
// <experiment dir>/artifacts/ (a shard's under <shard dir>/artifacts/), written the way TrialStore
// writes trial files. A trial in flight writes into <artifacts>/.staging/<folder>/ (each file through
// WriteFileAtomic); when the trial ends, before its trial file is stored, the staging folder replaces
// the trial's folder in one rename. So a stored trial's artifacts are complete, a killed trial leaves
// only a staging folder (removed by the next run, which holds the folder lock), and a recomputed trial
// replaces its folder. Rows refer to an artifact by its path relative to the experiment folder
// ("artifacts/<folder>/<name>"), which stays valid when `merge` copies the shards' folders.
#pragma once

#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench::experiments {

class ArtifactStore {
 public:
  /// `dir`: the artifacts folder (<experiment or shard dir>/artifacts).
  explicit ArtifactStore(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }

  /// The trial's folder name: the id with every character outside [A-Za-z0-9._=-] replaced by '_'
  /// (at most 80 of them), '-', and the first 8 hex digits of sha256(id), so distinct ids never share
  /// a folder ("max_epochs=1/model=cup_00" -> "max_epochs=1_model=cup_00-1b4f0c2e").
  static std::string FolderName(const std::string& trial_id);
  /// "artifacts/<folder>": the trial's folder relative to the experiment folder.
  static std::string RelativeFolder(const std::string& trial_id);
  /// Where the trial in flight writes: <dir>/.staging/<folder>.
  std::string StagingFor(const std::string& trial_id) const;
  /// <dir>/<folder>.
  std::string FolderFor(const std::string& trial_id) const;

  /// Ends a trial: its staging folder (if it wrote any file) replaces its folder; a trial that wrote
  /// none leaves no folder.
  Status Commit(const std::string& trial_id) const;
  /// Copies the trial's folder of `from` (if any) into this store, replacing this store's folder.
  Status Import(const ArtifactStore& from, const std::string& trial_id) const;
  /// Removes the staging folders of killed runs (call while holding the experiment folder's lock).
  Status RemoveStaging() const;
  /// Deletes every artifact (a fresh, non-resumed run).
  Status Clear() const;

 private:
  std::string dir_;
};

/// Writes `bytes` as `name` in the folder `staging_dir` of a trial in flight (atomically). `name`:
/// [A-Za-z0-9._-]+, not starting with '.'; otherwise InvalidInput.
Status WriteArtifactFile(const std::string& staging_dir, const std::string& name, std::string_view bytes);

}  // namespace perceptbench::experiments
