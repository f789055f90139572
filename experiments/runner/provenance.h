// Provenance recorded in every summary.json (reliability.md G10): where, how and from what a
// result came. Collected once per run.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace perceptbench::experiments {

struct GitState {
  std::string commit;  // "unknown" outside a git checkout
  bool dirty = false;  // tracked files modified
};

/// Git state of the source tree this binary was built from.
GitState ReadGitState();

/// Host, build and library facts: {"git": {...}, "build": {...}, "libraries": {...}, "host": {...}}, with
/// `git` as given (a run reads it when it starts: files edited or committed while it runs are not the
/// code that ran).
nlohmann::json CollectProvenance(const GitState& git);

/// Current UTC time as ISO 8601 ("2026-12-13T08:30:00Z").
std::string UtcNowIso8601();

}  // namespace perceptbench::experiments
