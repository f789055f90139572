// The "data" member of summary.json's provenance: the data root and a content hash of every data file
// the experiment read, from the log the loaders report to (datasets/core/data_files.h). `perceptbench
// compare` says when two runs read different data (reports/compare.h, CompareResult::data_note).
//
//   "data": {"root": "/work/shared/data",        the data root ("" when none is found)
//            "hash": "<sha256>",                 over (path, bytes, sha256) of every file, in path order
//            "file_count": 3, "bytes": 1234,     files read, their total size
//            "files": [{"path": "osd/learn/learn0.pcd", "bytes": 411, "sha256": "..."}, ...]}
// A path under the data root is given relative to it (so a copy of the same data elsewhere hashes the
// same), any other absolutely. A file that can no longer be read has "error" instead of its digest.
#pragma once

#include <nlohmann/json.hpp>

namespace perceptbench::experiments {

/// The "data" object above, from the files logged since the last ResetDataFileLog().
nlohmann::json CollectDataProvenance();

}  // namespace perceptbench::experiments
