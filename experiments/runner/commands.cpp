#include "experiments/runner/commands.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "datasets/core/data_root.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/runner/catalog.h"
#include "experiments/runner/library_output.h"
#include "experiments/runner/provenance.h"
#include "reports/history.h"
#include "experiments/runner/runner.h"
#include "methods/register_builtin.h"
#include "reports/compare.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace fs = std::filesystem;

namespace {

constexpr int kExitOk = 0, kExitFailed = 1, kExitBadInput = 2, kExitInterrupted = 130;

int ExitFor(const Status& s) {
  std::cerr << "error: " << s.message() << "\n";
  return (s.code() == StatusCode::kInvalidInput || s.code() == StatusCode::kNotFound) ? kExitBadInput : kExitFailed;
}

FamilyRegistry BuiltinFamilies() {
  FamilyRegistry r;
  RegisterBuiltinFamilies(r);
  return r;
}

Progress::Mode ParseProgress(const std::string& s) {
  if (s == "bar") return Progress::Mode::kBar;
  if (s == "log") return Progress::Mode::kLog;
  if (s == "quiet") return Progress::Mode::kQuiet;
  return Progress::Mode::kAuto;
}

std::atomic<bool>* g_stop = nullptr;
std::atomic<int> g_signals{0};

// Async-signal-safe: only atomics, write(2) and _exit(2).
void OnStopSignal(int) {
  auto say = [](const char* text) { [[maybe_unused]] ssize_t n = ::write(TerminalErrorFd(), text, std::strlen(text)); };
  if (g_signals.fetch_add(1) == 0) {
    say("\nperceptbench: stopping after the current trials (signal again to stop now)\n");
    if (g_stop != nullptr) g_stop->store(true);
    return;
  }
  say("\nperceptbench: stopping now; finished trials are kept (rerun with --resume to continue)\n");
  ::_exit(kExitInterrupted);
}

}  // namespace

void InstallStopSignalHandlers(std::atomic<bool>* stop) {
  g_stop = stop;
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

int CommandList(const CliOptions& o) {
  const bool all = o.list_what == "all";
  if (all || o.list_what == "experiments") {
    std::printf("experiments (%s):\n", o.experiments_dir.c_str());
    for (const auto& e : ListExperiments(o.experiments_dir)) {
      std::printf("  %-34s %-7s %s\n", e.id.c_str(), e.suite.c_str(), e.title.c_str());
    }
  }
  if (all || o.list_what == "families") {
    std::printf("task families:\n");
    for (const auto& [name, description] : BuiltinFamilies().List()) {
      std::printf("  %-34s %s\n", name.c_str(), description.c_str());
    }
  }
  if (all || o.list_what == "methods") {
    Registries registries;
    RegisterBuiltinMethods(registries);
    auto list = [](const char* family, const std::map<std::string, std::string>& methods) {
      std::printf("methods (%s):\n", family);
      for (const auto& [name, description] : methods) std::printf("  %-34s %s\n", name.c_str(), description.c_str());
    };
    list("classification", registries.classifiers.List());
    list("recognition", registries.pose_estimators.List());
    list("surface_reconstruction", registries.surface_reconstructors.List());
    list("odometry", registries.odometry.List());
    list("localization", registries.localizers.List());
    list("place_recognition", registries.place_recognizers.List());
    list("active_search", registries.searchers.List());
    list("local_features", registries.local_features.List());
    list("image_retrieval", registries.image_retrievers.List());
    list("detection_2d", registries.detectors_2d.List());
  }
  if (all || o.list_what == "datasets") {
    std::printf("datasets:\n  procedural CAD library: ");
    for (const auto& c : procedural::CadCategories()) std::printf("%s ", c.c_str());
    std::printf("\n");
    auto root = FindDataRoot();
    std::printf("  real data: %s\n", root.ok() ? root->c_str() : root.status().message().c_str());
  }
  return kExitOk;
}

namespace {

// RunOptions from the command line; a bad --seed, --size or --shard (or Slurm variables) is the status.
Result<RunOptions> RunOptionsFor(const CliOptions& o) {
  RunOptions options;
  options.out_root = o.out_root;
  options.threads = o.threads;
  if (!o.seed_text.empty()) {
    PB_ASSIGN_OR_RETURN(options.seed, ParseSeed(o.seed_text));
  }
  if (o.quick && !o.size.empty() && o.size != "quick") {
    return InvalidInput("run: --quick is --size quick; it contradicts --size " + o.size);
  }
  const std::optional<RunSize> size =
      o.quick ? std::optional<RunSize>(RunSize::kQuick) : ParseRunSize(o.size.empty() ? "full" : o.size);
  if (!size) {
    return InvalidInput("run: --size " + o.size + ": expected quick, default or full");
  }
  options.size = *size;
  options.resume = o.resume;
  options.cache_dir = o.cache_dir.empty() ? (fs::path(o.out_root) / ".cache").string() : o.cache_dir;
  if (o.cache_dir == "none") options.cache_dir.clear();
  PB_ASSIGN_OR_RETURN(options.cache_max_bytes, CacheMaxBytes(o.cache_max_size));
  options.capture_library_output = !o.verbose;
  options.command_line = o.command_line;
  options.progress = ParseProgress(o.progress);
  options.stop = o.stop;
  if (!o.shard_text.empty()) {
    PB_ASSIGN_OR_RETURN(options.shard, ParseShard(o.shard_text));
  } else {
    auto slurm = ShardFromSlurmEnvironment();
    if (!slurm.ok()) return slurm.status().WithContext("SLURM_ARRAY_TASK_ID/COUNT");
    if (*slurm) options.shard = **slurm;
  }
  return options;
}

// One experiment file of a run and whether `run --all` listed it (else it was named).
struct RunFile {
  std::string path;
  bool from_all = false;
};

}  // namespace

int CommandRun(const CliOptions& o) {
  std::vector<RunFile> files;
  if (o.all) {
    for (const auto& e : SuiteExperiments(ListExperiments(o.experiments_dir), o.suite)) files.push_back({e.path, true});
  }
  for (const auto& name : o.experiments) {
    auto path = ResolveExperiment(name, o.experiments_dir);
    if (!path.ok()) return ExitFor(path.status());
    files.push_back({*path, false});
  }
  if (files.empty()) {
    std::cerr << "error: run: name experiment files or ids, or pass --all (see `perceptbench list`)\n";
    return kExitBadInput;
  }
  auto options = RunOptionsFor(o);
  if (!options.ok()) return ExitFor(options.status());
  const FamilyRegistry families = BuiltinFamilies();
  size_t failed = 0, named_all_skipped = 0;
  std::vector<std::string> skipped;  // "<id>: <first skip>" of every all-skipped experiment
  for (const auto& file : files) {
    auto outcome = RunExperiment(file.path, families, *options);
    if (!outcome.ok()) return ExitFor(outcome.status());
    failed += outcome->failed_rows;
    std::fprintf(stderr, "%s: %zu trials (%zu run, %zu resumed), %zu failed rows -> %s\n", outcome->experiment_id.c_str(),
                 outcome->planned, outcome->computed, outcome->resumed, outcome->failed_rows, outcome->dir.c_str());
    if (!outcome->first_failure.empty()) std::fprintf(stderr, "  first failure: %s\n", outcome->first_failure.c_str());
    if (outcome->interrupted) {
      std::fprintf(stderr, "interrupted: finished trials are stored; rerun with --resume to continue\n");
      return kExitInterrupted;
    }
    if (outcome->AllSkipped()) {
      std::fprintf(stderr, "  every trial was skipped, nothing measured; the first: %s\n", outcome->first_skip.c_str());
      skipped.push_back(outcome->experiment_id + ": " + outcome->first_skip);
      named_all_skipped += file.from_all ? 0 : 1;
    }
  }
  if (!skipped.empty()) {
    std::fprintf(stderr, "skipped (every trial skipped%s):\n", o.all ? "; not a failure of run --all" : "");
    for (const auto& s : skipped) std::fprintf(stderr, "  %s\n", s.c_str());
  }
  if (options->shard.count == 1) {
    const Status index = WriteIndex(o.out_root);
    if (!index.ok()) return ExitFor(index);
    std::printf("%s\n", fs::absolute(fs::path(o.out_root) / "index.html").lexically_normal().c_str());
  }
  return failed > 0 || named_all_skipped > 0 ? kExitFailed : kExitOk;
}

int CommandMerge(const CliOptions& o) {
  auto outcomes = MergeShards(o.merge_inputs, BuiltinFamilies(), o.out_root, o.command_line);
  if (!outcomes.ok()) return ExitFor(outcomes.status());
  size_t failed = 0, all_skipped = 0;
  for (const auto& m : *outcomes) {
    failed += m.failed_rows;
    std::fprintf(stderr, "%s: merged %zu trials -> %s\n", m.experiment_id.c_str(), m.planned, m.dir.c_str());
    if (!m.first_failure.empty()) std::fprintf(stderr, "  first failure: %s\n", m.first_failure.c_str());
    if (m.AllSkipped()) {  // as `run` of a named experiment: nothing was measured
      std::fprintf(stderr, "  every trial was skipped, nothing measured; the first: %s\n", m.first_skip.c_str());
      ++all_skipped;
    }
  }
  const Status index = WriteIndex(o.out_root);
  if (!index.ok()) return ExitFor(index);
  return failed > 0 || all_skipped > 0 ? kExitFailed : kExitOk;
}

namespace {

// BASE/NEW may be a summary.json, an experiment folder or an output root.
Result<std::vector<reports::ExperimentReport>> ReadRun(const std::string& path) {
  std::string dir = path;
  if (fs::is_regular_file(path) && fs::path(path).filename() == "summary.json") dir = fs::path(path).parent_path().string();
  reports::ReadOptions read;
  read.read_rows = false;
  return reports::ReadExperimentTree(dir, read);
}

}  // namespace

int CommandCompare(const CliOptions& o) {
  auto base = ReadRun(o.compare_base);
  if (!base.ok()) return ExitFor(base.status().WithContext("compare BASE"));
  auto next = ReadRun(o.compare_new);
  if (!next.ok()) return ExitFor(next.status().WithContext("compare NEW"));
  reports::CompareOptions options;
  options.timing_noise_ratio = o.timing_noise_ratio;
  const Status valid = options.Validate();
  if (!valid.ok()) return ExitFor(valid);
  const auto results = reports::CompareAll(*base, *next, options);
  std::printf("%s", reports::FormatCompareTable(results).c_str());
  std::string html = o.compare_html;
  if (html.empty()) {
    const fs::path n(o.compare_new);
    html = ((fs::is_directory(n) ? n : n.parent_path()) / "compare.html").string();
  }
  const Status written = reports::WriteCompareHtml(html, results, o.compare_base, o.compare_new);
  if (!written.ok()) return ExitFor(written);
  std::fprintf(stderr, "compare: wrote %s\n", html.c_str());
  if (!o.history_csv.empty()) {
    const GitState git = ReadGitState();
    const Status appended = reports::AppendHistoryCsv(
        o.history_csv, reports::HistoryRowsFromReports(*next, UtcNowIso8601(), git.commit));
    if (!appended.ok()) return ExitFor(appended);
    if (fs::is_directory(o.compare_new) && !fs::exists(fs::path(o.compare_new) / "summary.json")) {
      const Status index = WriteIndex(o.compare_new, o.history_csv);
      if (!index.ok()) return ExitFor(index);
    }
  }
  const size_t no_baseline = reports::ExperimentsWithoutBaseline(results).size();
  if (no_baseline > 0) {
    std::fprintf(stderr, "compare: %zu experiment%s without a baseline (listed under NO BASELINE)%s\n", no_baseline,
                 no_baseline == 1 ? "" : "s", o.allow_no_baseline ? "; allowed by --allow-no-baseline" : "; exit 1");
  }
  const bool failed = reports::HasRegression(results) || (no_baseline > 0 && !o.allow_no_baseline);
  return failed ? kExitFailed : kExitOk;
}

}  // namespace perceptbench::experiments
