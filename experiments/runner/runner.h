// Runs experiment files: plan -> (shard) -> trials on worker threads -> trial store -> aggregate ->
// report files. Also merges shard outputs into exactly what an unsharded run writes (timings aside).
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/runner/progress.h"
#include "experiments/runner/task_family.h"
#include "experiments/spec/experiment_spec.h"

namespace perceptbench::experiments {

/// Part `index` (0-based) of `count`: trial i belongs to shard i % count.
struct ShardSpec {
  int index = 0;
  int count = 1;
  std::string DirName() const;  // "shard_1_of_3"
};
/// Parses "I/N" with 0 <= I < N.
Result<ShardSpec> ParseShard(const std::string& text);
/// From SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (minus SLURM_ARRAY_TASK_MIN); nullopt outside Slurm.
/// A value that is not a whole number is an error naming the variable.
Result<std::optional<ShardSpec>> ShardFromSlurmEnvironment();
/// Parses --seed: a decimal integer in [0, 2^64).
Result<uint64_t> ParseSeed(const std::string& text);
/// Plan indices of one shard, in plan order.
std::vector<size_t> ShardIndices(size_t total, const ShardSpec& shard);

struct RunOptions {
  std::string out_root = "reports/out";  // <out_root>/<experiment id>/...
  int threads = 1;
  ShardSpec shard;
  std::optional<uint64_t> seed;          // overrides the file's seed
  RunSize size = RunSize::kFull;         // which override block of each file is merged (--size)
  bool resume = false;                   // reuse finished trials of the same config hash
  std::string cache_dir;                 // render cache; empty = none (see WorkerContext::RenderCached)
  uint64_t cache_max_bytes = 0;          // its size cap, 0 = unbounded (datasets/cache/content_cache.h)
  /// Libraries' console output goes to each trial's log, not the terminal (experiments/runner/library_output.h).
  bool capture_library_output = false;
  std::string command_line;
  Progress::Mode progress = Progress::Mode::kAuto;
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop after trials in flight
};

struct RunOutcome {
  std::string experiment_id;
  std::string dir;          // where its files are
  size_t planned = 0;       // trials in this shard
  size_t computed = 0;      // trials run now
  size_t resumed = 0;       // trials reused from an earlier run
  size_t stale = 0;         // --resume: stored trials of another config hash, recomputed
  size_t rows = 0;  // result rows of the trials run or resumed
  size_t failed_rows = 0;
  std::string first_failure;  // "trial <id> (<method>): <message>" of the first failed row; empty when none
  size_t skipped_rows = 0;
  std::string first_skip;  // "trial <id> (<method>): <reason>" of the first skipped row; empty when none
  bool interrupted = false;
  bool report_written = false;  // unsharded runs and merges write the report
  /// Every row skipped (e.g. the real data is absent): nothing was measured.
  bool AllSkipped() const { return rows > 0 && skipped_rows == rows; }
};

/// An experiment file planned and checked as RunExperiment checks it before any work.
struct CheckedPlan {
  ExperimentSpec spec;
  std::unique_ptr<PlannedExperiment> plan;
};

/// Loads and plans `spec_path` in the view `options` asks for (quick or not, seed) and checks what can
/// be checked before any work: the family's keys, unknown keys and duplicate trial ids in both views
/// (as written and with its quick: overrides), metric names where the family lists them, and a shard
/// count over the plan's number of trials (some shards would be empty). Writes nothing. Errors are
/// InvalidInput naming file:line:col.
Result<CheckedPlan> PlanExperiment(const std::string& spec_path, const FamilyRegistry& families,
                                   const RunOptions& options);

/// Runs one experiment file. Bad spec -> InvalidInput naming file:line:col before any work starts
/// (PlanExperiment).
Result<RunOutcome> RunExperiment(const std::string& spec_path, const FamilyRegistry& families, const RunOptions& options);

/// Merges shard folders found under `inputs` (experiment roots or shard folders) into
/// <out_root>/<id>/. Refuses mixed commits or config hashes, duplicate or missing shards/trials.
Result<std::vector<RunOutcome>> MergeShards(const std::vector<std::string>& inputs, const FamilyRegistry& families,
                                            const std::string& out_root, const std::string& command_line);

/// Rewrites <out_root>/index.html from every <out_root>/*/summary.json, charting the nightly
/// history CSV at `history_csv` when given and present.
Status WriteIndex(const std::string& out_root, const std::string& history_csv = "");

}  // namespace perceptbench::experiments
