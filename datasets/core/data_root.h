// Where the real data lives: $PERCEPTBENCH_DATA, else ../shared/data beside the repository root.
// Tests and experiments that need it skip with a message naming the missing path (never fail for it).
#pragma once

#include <string>

#include "datasets/core/status.h"

namespace perceptbench {

/// The data root folder, or NotFound naming every path that was tried.
Result<std::string> FindDataRoot();
/// `<data root>/<relative>` if that exists, else NotFound naming the full path looked for.
Result<std::string> FindDataPath(const std::string& relative);

}  // namespace perceptbench
