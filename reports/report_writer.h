// One call per experiment output folder, and the matching reader (merge, compare and index use it).
//
// <out_dir>/results.csv       one row per (trial, method)                      csv_writer.h
// <out_dir>/tables/<id>.csv   each reproduced table in the paper's layout
// <out_dir>/report.html       self-contained page (charts inlined)           html_writer.h
// <out_dir>/summary.json      metrics, comparisons, figures, provenance, sha256 of results.csv
//                                                                               json_writer.h
// Every file is written atomically; summary.json is written last, so its presence means the folder is
// complete (a killed run leaves no summary.json, or the previous complete one).
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/json_writer.h"
#include "reports/result_model.h"

namespace perceptbench::reports {

struct WriteOptions {
  bool write_html = true;  // false: skip report.html (e.g. shard outputs that merge regenerates)
};

/// What WriteExperimentReport produced.
struct WrittenReport {
  std::string results_sha256;      // of results.csv's bytes (also in summary.json and report.html)
  std::vector<std::string> files;  // paths written, in write order
};

/// Validates `report` (ValidateRows, ValidateReportParts) before writing anything, then writes the
/// folder. Existing files are replaced; stale tables/<id>.csv of other ids are left alone.
Result<WrittenReport> WriteExperimentReport(const std::string& out_dir, const ExperimentReport& report,
                                            const WriteOptions& options = {});

struct ReadOptions {
  bool read_rows = true;     // false: summary.json only (rows empty), enough for compare and index
  bool verify_hash = true;   // results.csv must match summary.json's sha256 and row counts
};

/// Reads <dir>/summary.json and (unless !read_rows) <dir>/results.csv back into a full report, with
/// results.csv's columns typed by summary.json. Fails when results.csv's hash or counts do not match.
Result<ExperimentReport> ReadExperimentDir(const std::string& dir, const ReadOptions& options = {});

/// Experiment folders under `root`: `root` itself when it holds summary.json, else every immediate
/// sub-folder that does, sorted by name. NotFound when `root` does not exist or has none.
Result<std::vector<std::string>> FindExperimentDirs(const std::string& root);

/// ReadExperimentDir over FindExperimentDirs(root).
Result<std::vector<ExperimentReport>> ReadExperimentTree(const std::string& root,
                                                         const ReadOptions& options = {});

}  // namespace perceptbench::reports
