// Helpers shared by the renderer tests: a per-process OSMesa renderer and exact ray casting.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <optional>

#include "renderers/osmesa/osmesa_renderer.h"

namespace perceptbench::testing {

/// Sets LP_NUM_THREADS=0 (llvmpipe renders on the calling thread; avoids the exit hang, see
/// shared/reference/reliability.md 1.4) unless the environment already sets it. Must run before the
/// first context is created; the tests call it before CreateOsmesaRenderer.
inline void UseSingleThreadedLlvmpipe() { setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); }

inline std::unique_ptr<Renderer> MakeRenderer() {
  UseSingleThreadedLlvmpipe();
  auto r = CreateOsmesaRenderer();
  EXPECT_TRUE(r.ok()) << r.status().message();
  if (!r.ok()) return nullptr;
  return std::move(r).value();
}

/// Möller-Trumbore: distance t > 0 along `dir` (unit) from `origin` to the nearest triangle of `mesh`
/// (mesh in the same frame as the ray), or nullopt.
inline std::optional<double> RayMesh(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
  std::optional<double> best;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double dist = e2.dot(q) / det;
    if (dist > 0 && (!best || dist < *best)) best = dist;
  }
  return best;
}

}  // namespace perceptbench::testing
