// Helpers for the tests that run families on data the project has never seen (a user's mesh folder, a
// data root of the test's own): meshes scaled to millimetres and a PERCEPTBENCH_DATA override.
#pragma once

#include <stdlib.h>

#include <optional>
#include <string>

#include "datasets/mesh.h"

namespace perceptbench::test_util {

/// `mesh` with every coordinate in millimetres (x 1000).
inline Mesh Millimetres(Mesh mesh) {
  for (auto& v : mesh.vertices) v *= 1000.0f;
  return mesh;
}

/// Sets PERCEPTBENCH_DATA (datasets/core/data_root.h) while it lives; restores the earlier value after.
class ScopedDataRoot {
 public:
  ScopedDataRoot() {
    if (const char* data = std::getenv("PERCEPTBENCH_DATA")) saved_ = data;
  }
  ~ScopedDataRoot() {
    if (saved_) {
      ::setenv("PERCEPTBENCH_DATA", saved_->c_str(), 1);
    } else {
      ::unsetenv("PERCEPTBENCH_DATA");
    }
  }
  ScopedDataRoot(const ScopedDataRoot&) = delete;
  ScopedDataRoot& operator=(const ScopedDataRoot&) = delete;
  void Set(const std::string& root) const { ::setenv("PERCEPTBENCH_DATA", root.c_str(), 1); }

 private:
  std::optional<std::string> saved_;
};

}  // namespace perceptbench::test_util
