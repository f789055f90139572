#include "datasets/mesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

namespace perceptbench {

Eigen::AlignedBox3f Mesh::Bounds() const {
  PB_CHECK(!vertices.empty()) << "Bounds() of an empty mesh";
  Eigen::AlignedBox3f box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double Mesh::Diameter() const {
  double best = 0.0;
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3d a = vertices[i].cast<double>();
    for (size_t j = i + 1; j < vertices.size(); ++j) {
      best = std::max(best, (a - vertices[j].cast<double>()).squaredNorm());
    }
  }
  return std::sqrt(best);
}

double Mesh::SurfaceArea() const {
  double area = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = vertices[t[2]].cast<double>();
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

Status Mesh::Validate() const {
  if (vertices.empty()) return InvalidInput("mesh has no vertices");
  if (triangles.empty()) return InvalidInput("mesh has no triangles");
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) return InvalidInput("vertex " + std::to_string(i) + " is not finite");
  }
  const int n = static_cast<int>(vertices.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) {
        return InvalidInput("triangle " + std::to_string(i) + " has vertex index " + std::to_string(t[k]) +
                            " outside [0, " + std::to_string(n) + ")");
      }
    }
  }
  auto check_size = [&](size_t size, const char* name) -> Status {
    if (size != 0 && size != vertices.size()) {
      return InvalidInput(std::string(name) + " has " + std::to_string(size) + " entries for " +
                          std::to_string(vertices.size()) + " vertices");
    }
    return Status::Ok();
  };
  PB_RETURN_IF_ERROR(check_size(normals.size(), "normals"));
  PB_RETURN_IF_ERROR(check_size(colors.size(), "colors"));
  PB_RETURN_IF_ERROR(check_size(uvs.size(), "uvs"));
  if (!uvs.empty() && !texture) return InvalidInput("mesh has uvs but no texture");
  if (texture && uvs.empty()) return InvalidInput("mesh has a texture but no uvs (texture coordinates)");
  if (texture) {
    const RgbImage& t = *texture;
    if (t.width <= 0 || t.height <= 0 || t.channels != 3 || t.data.size() != size_t(t.width) * t.height * 3) {
      return InvalidInput("texture is " + std::to_string(t.width) + "x" + std::to_string(t.height) + "x" +
                          std::to_string(t.channels) + " with " + std::to_string(t.data.size()) +
                          " bytes; expected a non-empty 3-channel RGB image");
    }
  }
  return Status::Ok();
}

void Mesh::ComputeVertexNormals() {
  normals.assign(vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& t : triangles) {
    // Cross product length = 2 * area, so the sum is area weighted.
    const Eigen::Vector3f n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    for (int k = 0; k < 3; ++k) normals[t[k]] += n;
  }
  for (auto& n : normals) {
    const float len = n.norm();
    n = len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ();
  }
}

void Mesh::Append(const Mesh& other) {
  const bool keep_normals = (vertices.empty() || !normals.empty()) && !other.normals.empty();
  const bool keep_colors = (vertices.empty() || !colors.empty()) && !other.colors.empty();
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  if (keep_normals) {
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  } else {
    normals.clear();
  }
  if (keep_colors) {
    colors.insert(colors.end(), other.colors.begin(), other.colors.end());
  } else {
    colors.clear();
  }
  uvs.clear();  // a merged mesh has one texture at most; procedural merges use vertex colours
  texture.reset();
}

}  // namespace perceptbench
