// One file per finished trial under <experiment dir>/trials/: written atomically when the trial
// ends, so a killed run loses at most the trials in flight and --resume recomputes only those.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/result_model.h"

namespace perceptbench::experiments {

struct StoredTrial {
  std::string trial_id;
  std::string config_hash;  // of the experiment that produced it; a mismatch is never reused
  std::vector<reports::ResultRow> rows;
};

class TrialStore {
 public:
  explicit TrialStore(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }
  /// File name of a trial: first 20 hex digits of sha256(trial id) + ".json".
  std::string PathFor(const std::string& trial_id) const;
  Status Write(const StoredTrial& trial) const;
  /// The stored trial, nullopt when absent; an unreadable or corrupt file is an error naming it.
  Result<std::optional<StoredTrial>> Read(const std::string& trial_id) const;
  /// Deletes every stored trial (a fresh, non-resumed run).
  Status Clear() const;

 private:
  std::string dir_;
};

/// ResultRow <-> JSON text (values written with full precision so a round trip is exact).
std::string RowsToJson(const StoredTrial& trial);
Result<StoredTrial> RowsFromJson(const std::string& text, const std::string& source);

}  // namespace perceptbench::experiments
