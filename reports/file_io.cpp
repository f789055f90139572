#include "reports/file_io.h"

#include "datasets/core/atomic_file.h"
#include "datasets/core/sha256.h"

namespace perceptbench::reports {

// The shared core utilities (pb_core): one atomic writer and one SHA-256 for the whole harness.
Status AtomicWriteText(const std::string& path, std::string_view contents) { return WriteFileAtomic(path, contents); }

Result<std::string> ReadText(const std::string& path) { return ReadFile(path); }

std::string Sha256HexOf(std::string_view data) { return Sha256Hex(data); }

}  // namespace perceptbench::reports
