#include "datasets/procedural/primitives.h"

#include <cmath>
#include <map>
#include <utility>

namespace perceptbench::procedural {

Mesh MakeBox(double sx, double sy, double sz) {
  Mesh m;
  const Eigen::Vector3f h(sx / 2, sy / 2, sz / 2);
  // One quad per face: normal axis, sign. Vertices ordered counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const int base = static_cast<int>(m.vertices.size());
      const float du[4] = {-1, 1, 1, -1}, dv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[a] = du[k] * h[a];
        p[b] = dv[k] * h[b];
        m.vertices.push_back(p);
        Eigen::Vector3f n = Eigen::Vector3f::Zero();
        n[axis] = static_cast<float>(sign);
        m.normals.push_back(n);
      }
      // (a, b, axis) is a right-handed cycle, so (du, dv) counter-clockwise faces +axis.
      if (sign > 0) {
        m.triangles.emplace_back(base, base + 1, base + 2);
        m.triangles.emplace_back(base, base + 2, base + 3);
      } else {
        m.triangles.emplace_back(base, base + 2, base + 1);
        m.triangles.emplace_back(base, base + 3, base + 2);
      }
    }
  }
  return m;
}

Mesh MakeIcosphere(double radius, int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.emplace_back(tri[0], ab, ca);
      next.emplace_back(tri[1], bc, ab);
      next.emplace_back(tri[2], ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    f = std::move(next);
  }
  Mesh m;
  for (const auto& p : v) {
    m.vertices.push_back((p * radius).cast<float>());
    m.normals.push_back(p.cast<float>());
  }
  m.triangles = std::move(f);
  return m;
}

Mesh MakePlane(double sx, double sy) {
  Mesh m;
  const float hx = sx / 2, hy = sy / 2;
  m.vertices = {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}};
  m.normals.assign(4, Eigen::Vector3f::UnitZ());
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

Mesh MakeCylinder(double radius, double height, int segments) {
  Mesh m;
  const float h = height / 2;
  // Side: two rings with radial normals; caps: separate rings with axial normals plus a centre.
  for (int ring = 0; ring < 2; ++ring) {
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * M_PI * i / segments;
      m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), ring == 0 ? -h : h);
      m.normals.emplace_back(std::cos(a), std::sin(a), 0);
    }
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.triangles.emplace_back(i, j, segments + j);
    m.triangles.emplace_back(i, segments + j, segments + i);
  }
  for (int cap = 0; cap < 2; ++cap) {
    const float z = cap == 0 ? -h : h;
    const Eigen::Vector3f n(0, 0, cap == 0 ? -1 : 1);
    const int centre = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0, 0, z);
    m.normals.push_back(n);
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * M_PI * i / segments;
      m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
      m.normals.push_back(n);
    }
    for (int i = 0; i < segments; ++i) {
      const int a = centre + 1 + i, b = centre + 1 + (i + 1) % segments;
      if (cap == 0) {
        m.triangles.emplace_back(centre, b, a);
      } else {
        m.triangles.emplace_back(centre, a, b);
      }
    }
  }
  return m;
}

}  // namespace perceptbench::procedural
