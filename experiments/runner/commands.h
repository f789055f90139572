// The CLI's subcommands as functions (main.cpp only parses arguments). Each returns the exit code.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::experiments {

struct CliOptions {
  std::string command_line;
  std::string experiments_dir;
  const std::atomic<bool>* stop = nullptr;
  // list
  std::string list_what = "all";
  // run
  std::vector<std::string> experiments;
  bool all = false, quick = false, resume = false;  // --quick: the same as --size quick
  std::string size;                                 // --size quick|default|full (empty: full)
  std::string suite = "default";                    // --suite default|nightly: which files --all runs
  std::string out_root = "reports/out";
  std::string cache_dir;
  std::string cache_max_size;  // --cache-max-size (empty: PERCEPTBENCH_CACHE_MAX, else the default cap)
  bool verbose = false;        // --verbose: library console output stays on the terminal
  int threads = 1;
  std::string shard_text;
  std::string seed_text;  // --seed, parsed by ParseSeed (empty: the file's seed)
  std::string progress = "auto";
  // merge
  std::vector<std::string> merge_inputs;
  // compare
  std::string compare_base, compare_new, compare_html, history_csv;
  double timing_noise_ratio = 1.25;
  bool allow_no_baseline = false;  // --allow-no-baseline: an experiment without a baseline does not fail
  // cache stats|prune
  std::string cache_action;                     // "stats" or "prune"
  std::string cache_command_dir = "reports/out/.cache";
  std::string cache_prune_max_size, cache_prune_older_than;
  bool cache_prune_all = false;
  // render
  std::string render_model, render_mesh, render_views = "icosahedron_vertices", render_noise = "none";
  std::string render_out = "render_out";
  int render_level = 1, render_count = 8, render_width = 640, render_height = 480;
  double render_radius_m = 1.0;
  std::string render_units;  // --mesh file units: m, cm, mm or in ("" = metres unless --scale)
  double render_scale = 0;   // --mesh metres per file unit (0 = not given)
  // sequence (experiments/runner/sequence_command.cpp)
  std::string sequence_building, sequence_route, sequence_trajectory, sequence_out = "sequence_out";
  std::string sequence_seed = "0", sequence_noise = "kinect";
  int sequence_frames = 0, sequence_floor = 0, sequence_width = 640, sequence_height = 480;
};

/// SIGINT/SIGTERM for long commands: the first signal sets *stop (work stops after the trials or views
/// in flight) and prints "stopping after the current trials"; a second signal of either kind ends the
/// process at once with exit 130, keeping what is finished (each trial is stored when it ends).
/// `stop` must outlive the process.
void InstallStopSignalHandlers(std::atomic<bool>* stop);

int CommandList(const CliOptions& o);
int CommandRun(const CliOptions& o);
int CommandMerge(const CliOptions& o);
int CommandCompare(const CliOptions& o);
int CommandRender(const CliOptions& o);
int CommandCache(const CliOptions& o);  // experiments/runner/cache_command.cpp
int CommandSequence(const CliOptions& o);  // experiments/runner/sequence_command.cpp

/// The render cache's size cap of a run in bytes (0 = unlimited): `flag` (--cache-max-size), else
/// PERCEPTBENCH_CACHE_MAX, else kDefaultCacheMaxBytes. "unlimited" is accepted; InvalidInput naming the
/// source for a bad size or 0.
Result<uint64_t> CacheMaxBytes(const std::string& flag);

}  // namespace perceptbench::experiments
