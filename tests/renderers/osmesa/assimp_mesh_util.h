// Test/benchmark-only OBJ loading through assimp, until datasets/mesh_io's LoadMesh lands.
// Keeps positions and normals; gives every vertex one flat colour (the YCB textures are absent).
#pragma once

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <string>

#include "datasets/mesh.h"

namespace perceptbench::testing {

inline Result<Mesh> LoadMeshWithAssimp(const std::string& path,
                                       const Eigen::Vector3f& flat_color = Eigen::Vector3f(0.85f, 0.7f, 0.1f)) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    return InvalidInput(path + ": assimp could not read a mesh: " + importer.GetErrorString());
  }
  Mesh mesh;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* m = scene->mMeshes[mi];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned i = 0; i < m->mNumVertices; ++i) {
      mesh.vertices.emplace_back(m->mVertices[i].x, m->mVertices[i].y, m->mVertices[i].z);
      if (m->HasNormals()) mesh.normals.emplace_back(m->mNormals[i].x, m->mNormals[i].y, m->mNormals[i].z);
      mesh.colors.push_back(flat_color);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      if (m->mFaces[f].mNumIndices != 3) continue;
      const unsigned* idx = m->mFaces[f].mIndices;
      mesh.triangles.emplace_back(base + int(idx[0]), base + int(idx[1]), base + int(idx[2]));
    }
  }
  if (mesh.normals.size() != mesh.vertices.size()) mesh.ComputeVertexNormals();
  PB_RETURN_IF_ERROR(mesh.Validate().WithContext(path));
  return mesh;
}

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
