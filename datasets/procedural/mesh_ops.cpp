#include "datasets/procedural/mesh_ops.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace perceptbench::procedural {
namespace {

// Vertex position quantised to 1 micrometre: the identity of a point when meshes split vertices per face.
using PosKey = std::array<int64_t, 3>;
PosKey KeyOf(const Eigen::Vector3f& v) {
  return {std::llround(double(v.x()) * 1e6), std::llround(double(v.y()) * 1e6), std::llround(double(v.z()) * 1e6)};
}
struct PosKeyHash {
  size_t operator()(const PosKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (int64_t x : k) h = (h ^ static_cast<uint64_t>(x)) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};
struct EdgeKey {
  PosKey a, b;
  bool operator==(const EdgeKey& o) const { return a == o.a && b == o.b; }
};
struct EdgeKeyHash {
  size_t operator()(const EdgeKey& e) const { return PosKeyHash()(e.a) * 31u + PosKeyHash()(e.b); }
};

}  // namespace

MassProperties ComputeMassProperties(const Mesh& mesh) {
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T over the solid, about the origin
  // Shift to a point near the mesh so float-sized coordinates far from the origin do not lose precision.
  const Eigen::Vector3d ref = mesh.vertices.empty() ? Eigen::Vector3d::Zero()
                                                    : Eigen::Vector3d(mesh.vertices[0].cast<double>());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>() - ref;
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>() - ref;
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>() - ref;
    const double det = a.dot(b.cross(c));  // 6 x signed volume of the tetrahedron (0, a, b, c)
    const Eigen::Vector3d s = a + b + c;
    volume += det / 6.0;
    first += det / 24.0 * s;  // volume x tetrahedron centroid (s / 4)
    second += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties mp;
  mp.volume_m3 = volume;
  if (volume == 0.0) return mp;
  const Eigen::Vector3d com = first / volume;
  mp.center_of_mass = com + ref;
  const Eigen::Matrix3d c_com = second - volume * com * com.transpose();  // parallel-axis shift to the COM
  mp.inertia = c_com.trace() * Eigen::Matrix3d::Identity() - c_com;
  return mp;
}

Eigen::Vector3d SurfaceCentroid(const Mesh& mesh) {
  double area = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    const double w = 0.5 * (b - a).cross(c - a).norm();
    area += w;
    sum += w * (a + b + c) / 3.0;
  }
  if (area > 0) return sum / area;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) mean += v.cast<double>();
  return mesh.vertices.empty() ? mean : Eigen::Vector3d(mean / double(mesh.vertices.size()));
}

bool IsClosedManifold(const Mesh& mesh) {
  if (mesh.triangles.empty()) return false;
  std::vector<PosKey> keys(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) keys[i] = KeyOf(mesh.vertices[i]);
  std::unordered_map<EdgeKey, int, EdgeKeyHash> directed;
  directed.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const PosKey& a = keys[t[k]];
      const PosKey& b = keys[t[(k + 1) % 3]];
      if (a == b) return false;  // degenerate edge
      directed[EdgeKey{a, b}] += 1;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    auto it = directed.find(EdgeKey{edge.b, edge.a});
    if (it == directed.end() || it->second != 1) return false;
  }
  return true;
}

void FlipWinding(Mesh& mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  for (auto& n : mesh.normals) n = -n;
}

void OrientOutward(Mesh& mesh) {
  if (ComputeMassProperties(mesh).volume_m3 < 0) FlipWinding(mesh);
}

void TransformMesh(Mesh& mesh, const Eigen::Affine3d& transform) {
  const Eigen::Matrix3d normal_matrix = transform.linear().inverse().transpose();
  for (auto& v : mesh.vertices) v = (transform * v.cast<double>()).cast<float>();
  for (auto& n : mesh.normals) {
    const Eigen::Vector3d m = normal_matrix * n.cast<double>();
    const double len = m.norm();
    n = len > 0 ? Eigen::Vector3f((m / len).cast<float>()) : n;
  }
  if (transform.linear().determinant() < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
}

Eigen::Vector3d CenterOnBounds(Mesh& mesh) {
  if (mesh.vertices.empty()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d t = -mesh.Bounds().center().cast<double>();
  for (auto& v : mesh.vertices) v = (v.cast<double>() + t).cast<float>();
  return t;
}

void SetUniformColor(Mesh& mesh, const Eigen::Vector3f& rgb) { mesh.colors.assign(mesh.vertices.size(), rgb); }

void ComputeCreaseNormals(Mesh& mesh, double crease_angle_deg) {
  const size_t nf = mesh.triangles.size();
  std::vector<Eigen::Vector3d> area_normal(nf), unit_normal(nf);
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    area_normal[f] = (mesh.vertices[t[1]].cast<double>() - a).cross(mesh.vertices[t[2]].cast<double>() - a);
    const double len = area_normal[f].norm();
    unit_normal[f] = len > 0 ? Eigen::Vector3d(area_normal[f] / len) : Eigen::Vector3d::Zero();
  }
  // Faces incident to each distinct position (not index: split vertices at the same point share normals).
  std::unordered_map<PosKey, int, PosKeyHash> group_of_key;
  std::vector<int> group(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    group[i] = group_of_key.emplace(KeyOf(mesh.vertices[i]), static_cast<int>(group_of_key.size())).first->second;
  }
  std::vector<std::vector<int>> group_faces(group_of_key.size());
  for (size_t f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      auto& faces = group_faces[group[mesh.triangles[f][k]]];
      if (faces.empty() || faces.back() != static_cast<int>(f)) faces.push_back(static_cast<int>(f));
    }
  }
  const double cos_crease = std::cos(crease_angle_deg * M_PI / 180.0);
  Mesh out;
  out.texture = mesh.texture;
  const bool has_colors = mesh.colors.size() == mesh.vertices.size() && !mesh.colors.empty();
  const bool has_uvs = mesh.uvs.size() == mesh.vertices.size() && !mesh.uvs.empty();
  // New vertex per (old vertex, corner normal). Corners of one vertex whose normals agree within 1e-3 (their
  // face sets differ only by nearly coplanar faces) share a vertex, so no two output vertices at the same point
  // differ by a rounding-level normal (mesh importers would merge those).
  std::vector<std::vector<std::pair<Eigen::Vector3f, int>>> made(mesh.vertices.size());
  out.triangles.resize(nf);
  for (size_t f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (int g : group_faces[group[v]]) {
        if (unit_normal[f].dot(unit_normal[g]) >= cos_crease) n += area_normal[g];
      }
      if (n.norm() == 0) {
        for (int g : group_faces[group[v]]) n += area_normal[g];
      }
      const double len = n.norm();
      const Eigen::Vector3f nf32 = len > 0 ? Eigen::Vector3f((n / len).cast<float>()) : Eigen::Vector3f::UnitZ();
      int index = -1;
      for (const auto& [existing, id] : made[v]) {
        if ((existing - nf32).norm() < 1e-3f) {
          index = id;
          break;
        }
      }
      if (index < 0) {
        index = static_cast<int>(out.vertices.size());
        made[v].emplace_back(nf32, index);
        out.vertices.push_back(mesh.vertices[v]);
        out.normals.push_back(nf32);
        if (has_colors) out.colors.push_back(mesh.colors[v]);
        if (has_uvs) out.uvs.push_back(mesh.uvs[v]);
      }
      out.triangles[f][k] = index;
    }
  }
  if (!has_uvs) out.texture.reset();
  mesh = std::move(out);
}

}  // namespace perceptbench::procedural
