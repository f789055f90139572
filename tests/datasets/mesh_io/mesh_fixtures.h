// Tiny mesh files generated in code (no binary fixtures in the repository), shared by the mesh_io tests and
// the mesh-loader fuzzer's seed corpus: a unit right tetrahedron (volume 1/6, outward faces) in every format
// LoadMesh reads, plus a little-endian byte writer.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "datasets/mesh.h"

namespace perceptbench::test_util::mesh_fixtures {

template <typename T>
inline void Put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

inline std::string Base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = (uint8_t(in[i]) << 16) | (uint8_t(in[i + 1]) << 8) | uint8_t(in[i + 2]);
    for (int k = 3; k >= 0; --k) out += t[(v >> (6 * k)) & 63];
  }
  if (i + 1 == in.size()) {
    const uint32_t v = uint8_t(in[i]) << 16;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const uint32_t v = (uint8_t(in[i]) << 16) | (uint8_t(in[i + 1]) << 8);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

// Unit right tetrahedron, outward faces: volume 1/6.
inline const float kTetV[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
inline const int kTetF[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

inline std::string TetObj(float scale = 1.0f) {
  std::string s = "# tetrahedron\nmtllib tet.mtl\nusemtl blue\n";
  for (const auto& v : kTetV) s += "v " + std::to_string(v[0] * scale) + " " + std::to_string(v[1] * scale) + " " + std::to_string(v[2] * scale) + "\n";
  for (const auto& f : kTetF) s += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
  return s;
}
inline const char* kTetMtl = "newmtl blue\nKd 0.2 0.4 0.6\n";

inline std::string TetPlyAscii() {
  std::string s = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : kTetV) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (const auto& f : kTetF) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s;
}

inline std::string TetStlBinary() {
  std::string s(80, ' ');
  Put<uint32_t>(s, 4);
  for (const auto& f : kTetF) {
    for (int k = 0; k < 3; ++k) Put<float>(s, 0.0f);  // normal (recomputed by importers)
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) Put<float>(s, kTetV[f[k]][c]);
    }
    Put<uint16_t>(s, 0);
  }
  return s;
}

inline std::string TetOff() {
  std::string s = "OFF\n4 4 0\n";
  for (const auto& v : kTetV) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (const auto& f : kTetF) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s;
}

inline std::string TetBuffer() {
  std::string b;
  for (const auto& v : kTetV) {
    for (float c : v) Put<float>(b, c);
  }
  for (const auto& f : kTetF) {
    for (int i : f) Put<uint16_t>(b, static_cast<uint16_t>(i));
  }
  return b;  // 48 + 24 bytes
}

// glTF 2 JSON of the tetrahedron, scaled by 2 at its node, red base colour; `buffer` is the buffers[0] object.
inline std::string TetGltfJson(const std::string& buffer, unsigned index_count = 12) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
         R"("nodes":[{"mesh":0,"scale":[2,2,2]}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],)"
         R"("materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,0,0,1]}}],)"
         R"("buffers":[)" + buffer + R"(],)"
         R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},)"
         R"({"bufferView":1,"componentType":5123,"count":)" + std::to_string(index_count) + R"(,"type":"SCALAR"}]})";
}

inline std::string TetGltf(unsigned index_count = 12) {
  const std::string buf = TetBuffer();
  return TetGltfJson(R"({"byteLength":72,"uri":"data:application/octet-stream;base64,)" + Base64(buf) + R"("})", index_count);
}

inline std::string TetGlb(int64_t bin_chunk_length_override = -1) {
  std::string json = TetGltfJson(R"({"byteLength":72})");
  while (json.size() % 4) json += ' ';
  const std::string bin = TetBuffer();  // 72 bytes, already 4-aligned
  std::string s;
  Put<uint32_t>(s, 0x46546C67u);
  Put<uint32_t>(s, 2);
  Put<uint32_t>(s, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  Put<uint32_t>(s, static_cast<uint32_t>(json.size()));
  Put<uint32_t>(s, 0x4E4F534Au);
  s += json;
  Put<uint32_t>(s, static_cast<uint32_t>(bin_chunk_length_override >= 0 ? bin_chunk_length_override : bin.size()));
  Put<uint32_t>(s, 0x004E4942u);
  s += bin;
  return s;
}

// OBJ text of a mesh (positions and faces only).
inline std::string ToObj(const Mesh& m) {
  std::string s;
  for (const auto& v : m.vertices) s += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : m.triangles) s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return s;
}

}  // namespace perceptbench::test_util::mesh_fixtures
