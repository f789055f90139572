// Whether two runs read the same data: their summary.json provenance "data" members
// (experiments/runner/data_provenance.h) compared by content hash.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace perceptbench::reports {

/// "" when both provenances hold the same data.hash, or when either holds none (runs from before data
/// hashes were recorded); else one line saying the two sides read different data: both hashes, file
/// counts, and the files whose digest differs or that only one side read (the first few by path),
/// e.g. "the two sides read different data: data hash 3f2a..(2 files) vs 9c41..(2 files); differ:
/// osd/learn/learn0.pcd".
std::string DataDifference(const nlohmann::json& base_provenance, const nlohmann::json& next_provenance);

}  // namespace perceptbench::reports
