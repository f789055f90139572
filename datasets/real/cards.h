// Data-set cards: per-dataset facts (file names, sizes, label schemes, scene types) kept as JSON files
// in datasets/real/cards/ and read at run time (DESIGN.md: "per-dataset facts live in data files").
#pragma once

#include <string>

namespace perceptbench {

/// `<source tree>/datasets/real/cards/<file_name>` (the tree this binary was built from).
std::string DatasetCardPath(const std::string& file_name);

}  // namespace perceptbench
