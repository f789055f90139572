// Writes a textured mesh as OBJ + MTL + PNG, the layout the assimp loader (datasets/mesh_io) reads:
// for tests that need a textured mesh file or a mesh folder of them.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "datasets/image_png.h"
#include "datasets/mesh.h"

namespace perceptbench::test_support {

/// <dir>/<stem>.obj (positions and uvs, 1-based faces), <dir>/<stem>.mtl (material "label", Kd 1 1 1,
/// map_Kd <texture_file>) and <dir>/<texture_file> (the PNG of mesh.texture). REQUIRES: mesh.texture set
/// and one uv per vertex.
inline void WriteTexturedObj(const Mesh& mesh, const std::filesystem::path& dir, const std::string& stem,
                             const std::string& texture_file) {
  std::filesystem::create_directories(dir);
  std::ofstream obj(dir / (stem + ".obj"));
  obj << "mtllib " << stem << ".mtl\nusemtl label\n";
  for (const auto& v : mesh.vertices) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& uv : mesh.uvs) obj << "vt " << uv.x() << " " << uv.y() << "\n";
  for (const auto& t : mesh.triangles) {
    obj << "f";
    for (int k = 0; k < 3; ++k) obj << " " << t[k] + 1 << "/" << t[k] + 1;
    obj << "\n";
  }
  std::ofstream(dir / (stem + ".mtl")) << "newmtl label\nKd 1 1 1\nmap_Kd " << texture_file << "\n";
  std::ofstream(dir / texture_file, std::ios::binary) << EncodeRgbPng(*mesh.texture).value();
}

}  // namespace perceptbench::test_support
