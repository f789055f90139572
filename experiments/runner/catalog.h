// Finds experiment files: by path, by id, or by "<paper folder>/<file stem>" under experiments/.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::experiments {

struct CatalogEntry {
  std::string path;   // absolute path of the YAML file
  std::string id;     // its id: key
  std::string title;  // its title: key
  std::string suite;  // its suite: key, "default" when absent (experiment_spec.h, Suite)
};

/// Every experiment file under `experiments_dir` (*/*.yaml, except baselines/), sorted by path.
/// Files that fail to parse are listed with an empty id and the error as title.
std::vector<CatalogEntry> ListExperiments(const std::string& experiments_dir);

/// The files `run --all --suite <suite>` runs: for "default" the entries whose suite is "default"
/// (the papers' tables, figures and claims); for "nightly" every entry.
std::vector<CatalogEntry> SuiteExperiments(const std::vector<CatalogEntry>& entries, const std::string& suite);

/// Resolves a CLI argument to a file: an existing path, an id, or "p01_cvfh/table1" (stem).
Result<std::string> ResolveExperiment(const std::string& name, const std::string& experiments_dir);

}  // namespace perceptbench::experiments
