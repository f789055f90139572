// The data files a run reads, for provenance (summary.json "data"): loaders of files that are data
// (clouds, meshes and their textures, BOP JSON and images, data-set READMEs) report every file they
// open with RecordDataFileRead; the runner resets the log before each experiment and digests the
// files it holds when the report is written. Digests (size + SHA-256) are cached by path, size and
// modification time, so a file read by several experiments of one process is hashed once.
// Thread-safe: every function may be called from any thread.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench {

/// Adds `path` (made absolute and lexically normal) to the log. A path logged twice is kept once.
void RecordDataFileRead(const std::string& path);

/// The logged paths, ascending.
std::vector<std::string> DataFilesRead();

/// Empties the log (the runner calls it before each experiment).
void ResetDataFileLog();

/// One file's identity by content.
struct DataFileDigest {
  std::string path;     // absolute
  int64_t bytes = 0;    // file size
  std::string sha256;   // lower-case hex of the bytes
};

/// Size and SHA-256 of `path`, from the cache when the file's size and modification time are those
/// of the cached entry. NotFound/IoError naming the path when it cannot be read.
Result<DataFileDigest> DigestDataFile(const std::string& path);

}  // namespace perceptbench
