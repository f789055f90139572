// Test models and geometric checks shared by the scene tests.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "datasets/mesh.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::testing {

inline CadModel ModelFromMesh(const std::string& id, Mesh mesh, Eigen::Vector3f com = Eigen::Vector3f::Zero()) {
  CadModel m;
  m.id = id;
  m.category = id;
  m.mesh = std::make_shared<Mesh>(std::move(mesh));
  m.center_of_mass = com;
  return m;
}

// A small household-like set built from primitives (centred, so the centre of mass is the origin).
inline std::vector<CadModel> PrimitiveModels() {
  return {ModelFromMesh("tall_box", procedural::MakeBox(0.06, 0.08, 0.18)),
          ModelFromMesh("can", procedural::MakeCylinder(0.035, 0.12, 32)),
          ModelFromMesh("ball", procedural::MakeIcosphere(0.04, 2)),
          ModelFromMesh("flat_box", procedural::MakeBox(0.15, 0.10, 0.04))};
}

inline double Cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain; counter-clockwise hull without collinear points.
inline std::vector<Eigen::Vector2d> ConvexHull2(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance of q inside a counter-clockwise convex polygon (> 0 inside).
inline double InsideMargin(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  double m = 1e300;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    m = std::min(m, Cross2(a, b, q) / (b - a).norm());
  }
  return m;
}

}  // namespace perceptbench::testing
