// Small mesh helpers shared by the renderer tests and benchmarks.
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "datasets/mesh.h"

namespace perceptbench::testing {

/// Area-weighted triangle centroid, as PCL's RenderViewsTesselatedSphere centres the model.
inline Eigen::Vector3d AreaWeightedCentroid(const Mesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    const double ar = 0.5 * (b - a).cross(c - a).norm();
    sum += ar * (a + b + c) / 3.0;
    area += ar;
  }
  return sum / area;
}

/// A latitude-longitude sphere centred at the origin with outward unit normals and uvs (u along the
/// longitude, v = 1 at the +z pole; the seam column is duplicated): 2 * segments pole triangles plus
/// 2 * segments * (rings - 2) others.
inline Mesh LatLongSphere(double radius_m, int rings, int segments) {
  Mesh m;
  for (int i = 0; i <= rings; ++i) {
    const double lat = M_PI * i / rings;  // 0 at +z
    for (int j = 0; j <= segments; ++j) {
      const double lon = 2 * M_PI * j / segments;
      const Eigen::Vector3f n(std::sin(lat) * std::cos(lon), std::sin(lat) * std::sin(lon), std::cos(lat));
      m.vertices.push_back(float(radius_m) * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(float(j) / segments, 1.0f - float(i) / rings);
    }
  }
  auto id = [segments](int i, int j) { return i * (segments + 1) + j; };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      if (i > 0) m.triangles.emplace_back(id(i, j), id(i + 1, j), id(i, j + 1));
      if (i < rings - 1) m.triangles.emplace_back(id(i, j + 1), id(i + 1, j), id(i + 1, j + 1));
    }
  }
  return m;
}

}  // namespace perceptbench::testing
