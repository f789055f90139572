// Independent mesh checks shared by the procedural and mesh_io tests (deliberately not the library's own
// IsClosedManifold / ComputeMassProperties, so a bug there cannot hide itself).
#pragma once

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "datasets/mesh.h"

namespace perceptbench::test_util {

// Watertight (closed 2-manifold): every undirected edge is shared by exactly two triangles with
// opposite orientation. Positions are compared, not indices, since flat-shaded meshes split vertices.
inline bool IsWatertight(const Mesh& m) {
  auto key = [&](int i) {
    const auto& v = m.vertices[i];
    return std::make_tuple(std::lround(v.x() * 1e6), std::lround(v.y() * 1e6), std::lround(v.z() * 1e6));
  };
  std::map<std::pair<decltype(key(0)), decltype(key(0))>, int> directed;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) directed[{key(t[k]), key(t[(k + 1) % 3])}] += 1;
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    auto it = directed.find({edge.second, edge.first});
    if (it == directed.end() || it->second != 1) return false;
  }
  return !m.triangles.empty();
}

// Signed volume by the divergence theorem: positive iff triangles face outward.
inline double SignedVolume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    v += m.vertices[t[0]].cast<double>().dot(m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6.0;
  }
  return v;
}

}  // namespace perceptbench::test_util
