// Turns the rows of a finished (or merged) experiment into its report files: fills the common
// parts of the ExperimentReport (paper, tolerances, published-vs-ours, provenance), lets the family
// aggregate, and hands it to reports/ for results.csv, tables/, summary.json and report.html.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/runner/provenance.h"
#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

/// Facts about the run that go into provenance.
struct RunContext {
  std::string started_utc;
  std::string finished_utc;
  int threads = 1;
  std::string command_line;
  std::string renderer;   // GL renderer description, empty when nothing was rendered
  int merged_shards = 0;  // > 0 when written by `merge`
  std::string cache_dir;  // render cache, empty = none
  uint64_t cache_hits = 0, cache_misses = 0;
  GitState git = ReadGitState();  // the source tree's state when the run started
};

/// Builds the report (family aggregation + common parts) without writing anything.
Result<reports::ExperimentReport> BuildReport(const ExperimentSpec& spec, const PlannedExperiment& plan,
                                              const std::vector<reports::ResultRow>& rows, const RunContext& context);

/// BuildReport, then writes every report file into `dir` (atomically, file by file).
Status WriteExperimentOutputs(const ExperimentSpec& spec, const PlannedExperiment& plan,
                              const std::vector<reports::ResultRow>& rows, const RunContext& context,
                              const std::string& dir);

}  // namespace perceptbench::experiments
