// Small mesh helpers shared by the renderer benchmark and the PCL peer test.
#pragma once

#include <Eigen/Core>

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

}  // namespace perceptbench::testing
