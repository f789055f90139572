// Small helpers shared by test sources. Test executables are unity builds (tests/CMakeLists.txt), so a
// helper that two test files both need lives here rather than in each file's anonymous namespace.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <limits>
#include <string>

namespace perceptbench::test_support {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A fresh empty directory <system temp>/pb_<name>_<pid> (an older one of that name is removed first).
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("pb_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace perceptbench::test_support
