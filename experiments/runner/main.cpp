// perceptbench: the command-line front end. Exit codes: 0 success, 1 failed samples or a
// regression, 2 bad input (config, file, parameter), 130 interrupted (finished trials are kept).
#include <CLI/CLI.hpp>

#include <cstdlib>

#include <filesystem>
#include <iostream>

#include "datasets/core/process_memory.h"
#include "experiments/runner/catalog.h"
#include "experiments/runner/commands.h"

namespace pb = perceptbench;
namespace ex = perceptbench::experiments;

namespace {

std::atomic<bool> g_stop{false};

std::string JoinArgs(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  // llvmpipe renders on the calling worker thread, so --threads bounds rendering too (and no extra
  // llvmpipe threads hang at exit); a user's own LP_NUM_THREADS wins.
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  pb::KeepLargeFrameBlocksMapped();
  CLI::App app{"perceptbench: reproduce 2011 robot-perception papers on rendered stand-in data"};
  app.require_subcommand(1);
  ex::CliOptions o;
  o.command_line = JoinArgs(argc, argv);
  o.experiments_dir = PB_EXPERIMENTS_DIR;
  o.stop = &g_stop;

  auto* list = app.add_subcommand("list", "List experiments, task families, methods and datasets");
  list->add_option("what", o.list_what, "experiments | families | methods | datasets (default: all)")
      ->check(CLI::IsMember({"experiments", "families", "methods", "datasets", "all"}));

  auto* run = app.add_subcommand("run", "Run experiment files or ids and write their reports");
  run->add_option("experiments", o.experiments, "experiment files, ids, or <paper>/<table> names");
  run->add_flag("--all", o.all,
                "run the experiments under experiments/ of one suite (--suite; default: the papers' tables, figures "
                "and claims)");
  run->add_option("--suite", o.suite,
                  "with --all: default (the papers' tables, figures and claims; scripts/run.sh) | nightly (every "
                  "file: also head-to-head examples, sanity checks and studies beyond the papers; "
                  "scripts/nightly.sh)")
      ->check(CLI::IsMember({"default", "nightly"}));
  run->add_option("--size", o.size,
                  "quick (CI smoke, the file's quick: overrides) | default (scripts/run.sh: the default: "
                  "overrides, meaningful numbers) | full (the file as written, the paper's sizes; the default)")
      ->check(CLI::IsMember({"quick", "default", "full"}));
  run->add_flag("--quick", o.quick, "the same as --size quick");
  run->add_option("--out", o.out_root, "output root (default reports/out)");
  run->add_option("--cache", o.cache_dir, "render cache directory (default <out>/.cache; 'none' disables it)");
  run->add_option("--cache-max-size", o.cache_max_size,
                  "render cache size cap, e.g. 2G (K, M, G, T: powers of 1024; 'unlimited'); least recently used "
                  "entries go first (default $PERCEPTBENCH_CACHE_MAX, else 4G)");
  run->add_flag("--verbose", o.verbose,
                "show the libraries' own console output (PCL, VTK warnings) on the terminal instead of only in "
                "each trial's artifacts/<trial>/log.txt");
  run->add_option("--threads", o.threads, "worker threads (default 1)")->check(CLI::Range(1, 256));
  run->add_option("--shard", o.shard_text, "run part I of N (0-based I/N); also read from SLURM_ARRAY_TASK_ID/COUNT");
  run->add_option("--seed", o.seed_text, "override the experiment seed (a whole number >= 0)");
  run->add_flag("--resume", o.resume, "keep finished trials of the same configuration, run only the rest");
  run->add_option("--progress", o.progress, "auto | bar | log | quiet")
      ->check(CLI::IsMember({"auto", "bar", "log", "quiet"}));

  auto* merge = app.add_subcommand("merge", "Merge shard outputs into the report an unsharded run writes");
  merge->add_option("dirs", o.merge_inputs, "output roots or shard folders")->required();
  merge->add_option("--out", o.out_root, "output root (default reports/out)");

  auto* compare = app.add_subcommand(
      "compare", "Compare two runs; exit 1 when a metric regressed or an experiment of NEW has no baseline");
  compare->add_option("base", o.compare_base, "baseline: summary.json, experiment folder or output root")->required();
  compare->add_option("new", o.compare_new, "new run: same forms as base")->required();
  compare->add_option("--html", o.compare_html, "write compare.html here (default: beside NEW)");
  compare->add_option("--timing-ratio", o.timing_noise_ratio, "timings regress past this new/base ratio of medians (default 1.25)");
  compare->add_option("--history", o.history_csv, "append NEW's metrics to this history CSV and chart it in NEW's index");
  compare->add_flag("--allow-no-baseline", o.allow_no_baseline,
                    "an experiment of NEW without a baseline is listed (NO BASELINE) but does not make the exit 1");

  auto* render = app.add_subcommand("render", "Dump rendered views of a model as PNG and PCD for inspection");
  render->add_option("--model", o.render_model, "procedural category[:variant], e.g. mug:2");
  render->add_option("--mesh", o.render_mesh, "a mesh file (OBJ, PLY, STL, OFF, glTF)");
  render->add_option("--units", o.render_units, "units of the --mesh file: m (default), cm, mm or in");
  render->add_option("--scale", o.render_scale, "or metres per --mesh file unit, e.g. 0.001");
  render->add_option("--views", o.render_views, "icosahedron_vertices | icosahedron_faces | yaw_ring | turntable");
  render->add_option("--level", o.render_level, "icosahedron subdivision level (default 1)");
  render->add_option("--count", o.render_count, "views for yaw_ring (default 8)");
  render->add_option("--radius", o.render_radius_m, "camera distance, metres (default 1.0)");
  render->add_option("--width", o.render_width, "pixels (default 640)");
  render->add_option("--height", o.render_height, "pixels (default 480)");
  render->add_option("--noise", o.render_noise, "none | kinect (default none)");
  render->add_option("--out", o.render_out, "output folder (default render_out)");

  auto* sequence = app.add_subcommand("sequence", "Render an RGB-D tour of a procedural building into a TUM RGB-D folder");
  sequence->add_option("--building", o.sequence_building, "BuildingParams as YAML or JSON (datasets/worlds/building_params.h)")->required();
  sequence->add_option("--seed", o.sequence_seed, "building, route and noise seed (default 0)");
  sequence->add_option("--route", o.sequence_route, "RouteParams as YAML or JSON (speed, rate, sensor height and pitch, ...)");
  sequence->add_option("--trajectory", o.sequence_trajectory, "render along this TUM trajectory (T_world_camera) instead of the floor tour");
  sequence->add_option("--floor", o.sequence_floor, "the floor to tour (default 0)");
  sequence->add_option("--frames", o.sequence_frames, "at most this many frames (default 0: the whole route)");
  sequence->add_option("--width", o.sequence_width, "pixels (default 640)");
  sequence->add_option("--height", o.sequence_height, "pixels (default 480)");
  sequence->add_option("--noise", o.sequence_noise, "kinect (default) | none");
  sequence->add_option("--out", o.sequence_out, "the TUM folder to write (default sequence_out)");

  auto* cache = app.add_subcommand("cache", "Inspect or shrink a render cache");
  cache->require_subcommand(1);
  auto* cache_stats = cache->add_subcommand("stats", "Entries, size by kind, oldest/newest access, recorded hits and misses");
  cache_stats->add_option("dir", o.cache_command_dir, "cache directory (default reports/out/.cache)");
  auto* cache_prune = cache->add_subcommand(
      "prune", "Remove entries, least recently used first (no option: down to the cap runs use)");
  cache_prune->add_option("dir", o.cache_command_dir, "cache directory (default reports/out/.cache)");
  cache_prune->add_option("--max-size", o.cache_prune_max_size, "keep at most this much, e.g. 2G or 500M (0 empties it)");
  cache_prune->add_option("--older-than", o.cache_prune_older_than, "remove entries not used for this long, e.g. 30d, 12h");
  cache_prune->add_flag("--all", o.cache_prune_all, "remove every entry (the directory stays a working cache)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  ex::InstallStopSignalHandlers(&g_stop);
  if (list->parsed()) return ex::CommandList(o);
  if (run->parsed()) return ex::CommandRun(o);
  if (merge->parsed()) return ex::CommandMerge(o);
  if (compare->parsed()) return ex::CommandCompare(o);
  if (render->parsed()) return ex::CommandRender(o);
  if (sequence->parsed()) return ex::CommandSequence(o);
  if (cache->parsed()) {
    o.cache_action = cache_stats->parsed() ? "stats" : "prune";
    return ex::CommandCache(o);
  }
  return 2;
}
