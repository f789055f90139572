// Atomic file output: write to a temp file in the same directory, fsync, rename, fsync the directory.
// A reader never sees a torn file; a killed writer leaves at most a "*.tmp.<pid>" file behind.
#pragma once

#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench {

/// Atomically replaces `path` with `contents`; creates missing parent directories.
Status WriteFileAtomic(const std::string& path, std::string_view contents);
/// Reads a whole file; NotFound when absent, IoError when unreadable.
Result<std::string> ReadFile(const std::string& path);

}  // namespace perceptbench
