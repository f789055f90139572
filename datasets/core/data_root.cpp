#include "datasets/core/data_root.h"

#include <cstdlib>
#include <filesystem>

#include "build_info.h"

namespace perceptbench {

Result<std::string> FindDataRoot() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("PERCEPTBENCH_DATA"); env != nullptr && *env != '\0') {
    if (fs::is_directory(env)) return fs::canonical(env).string();
    return NotFound(std::string("PERCEPTBENCH_DATA=") + env + " is not a directory");
  }
  const fs::path beside = fs::path(PB_SOURCE_DIR) / ".." / "shared" / "data";
  if (fs::is_directory(beside)) return fs::canonical(beside).string();
  return NotFound("no data root: PERCEPTBENCH_DATA is unset and " + beside.lexically_normal().string() +
                  " does not exist");
}

Result<std::string> FindDataPath(const std::string& relative) {
  PB_ASSIGN_OR_RETURN(std::string root, FindDataRoot());
  const std::filesystem::path p = std::filesystem::path(root) / relative;
  if (!std::filesystem::exists(p)) return NotFound(p.string() + " does not exist");
  return p.string();
}

}  // namespace perceptbench
