// File helpers of pb_reports: thin names over the shared core utilities (pb_core:
// datasets/core/atomic_file.h, sha256.h). pb_core is the dependency-free base every module links;
// reports still never depend on pb_datasets or later modules (DESIGN.md).
#pragma once

#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench::reports {

/// Atomically replaces `path` with `contents` (temp file in the same directory, fsync, rename,
/// directory fsync; reliability.md G5). Creates missing parent directories. A killed writer leaves at
/// most a "<path>.tmp.<pid>.<n>" file, never a torn `path`.
Status AtomicWriteText(const std::string& path, std::string_view contents);
/// Reads a whole file; NotFound when absent, IoError when unreadable.
Result<std::string> ReadText(const std::string& path);
/// Lower-case hex SHA-256 of `data` (OpenSSL EVP).
std::string Sha256HexOf(std::string_view data);

}  // namespace perceptbench::reports
