// The binary PLY that assimp 5.2 misreads (body starting with 0x0a) is loaded through its ASCII rewrite, and
// the rewrite prints every value so that it parses back to the same binary value.
#include "datasets/mesh_io/ply_ascii.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;
using mesh_io_internal::AssimpMisreadsBinaryPly;
using mesh_io_internal::BinaryPlyToAscii;

template <typename T>
std::string BytesOf(T v, bool big_endian) {
  std::string b(sizeof(T), '\0');
  std::memcpy(b.data(), &v, sizeof(T));
  if (big_endian) std::reverse(b.begin(), b.end());
  return b;
}

// One vertex (float x, double w, uchar flag) and one face (uchar count, int indices) in either byte order.
std::string TinyBinaryPly(bool big_endian) {
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment kept\nelement vertex 1\nproperty float x\nproperty double w\nproperty uchar flag\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  s += BytesOf(-0.04f, big_endian) + BytesOf(0.1, big_endian) + BytesOf<uint8_t>(200, big_endian);
  s += BytesOf<uint8_t>(3, big_endian) + BytesOf<int32_t>(0, big_endian) + BytesOf<int32_t>(-7, big_endian) +
       BytesOf<int32_t>(2147483647, big_endian);
  return s;
}

TEST(PlyAsciiRewriteTest, PrintsEveryValueSoThatItParsesBackExactly) {
  const std::string expected =
      "ply\nformat ascii 1.0\ncomment kept\nelement vertex 1\nproperty float x\nproperty double w\n"
      "property uchar flag\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "-0.0399999991 0.10000000000000001 200\n3 0 -7 2147483647\n";
  for (bool big_endian : {false, true}) {
    auto ascii = BinaryPlyToAscii(TinyBinaryPly(big_endian));
    ASSERT_TRUE(ascii.ok()) << ascii.status().message();
    EXPECT_EQ(*ascii, expected) << (big_endian ? "big" : "little") << " endian";
    EXPECT_EQ(std::stof("-0.0399999991"), -0.04f);  // 9 significant digits round-trip a float
  }
}

TEST(PlyAsciiRewriteTest, DetectsOnlyTheBodyByteAssimpDrops) {
  const std::string le = TinyBinaryPly(false);  // -0.04f little-endian starts with 0a
  EXPECT_TRUE(AssimpMisreadsBinaryPly(le));
  EXPECT_FALSE(AssimpMisreadsBinaryPly(TinyBinaryPly(true)));  // big-endian starts with bd
  EXPECT_FALSE(AssimpMisreadsBinaryPly("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n\n"));
}

TEST(PlyAsciiRewriteTest, TruncatedBodyAndTextFormatsAreErrors) {
  const std::string le = TinyBinaryPly(false);
  auto truncated = BinaryPlyToAscii(le.substr(0, le.size() - 2));
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.status().message().find("shorter than its header declares"), std::string::npos);
  EXPECT_FALSE(BinaryPlyToAscii("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n").ok());
  EXPECT_FALSE(BinaryPlyToAscii("ply\nformat binary_little_endian 1.0\nelement v 1\nproperty float16 x\nend_header\n").ok());
}

// An 80 mm box written by SaveMeshPly starts its body with 0a (x = -0.04 f): it loads, in-process and isolated,
// with the same vertices as its ASCII twin.
TEST(PlyAsciiRewriteTest, BoxWhoseBinaryBodyStartsWithNewlineLoads) {
  const fs::path dir = test_support::FreshTempDir("ply_ascii_box");
  const Mesh box = procedural::MakeBox(0.08, 0.12, 0.05);
  const std::string binary = (dir / "box_binary.ply").string(), ascii = (dir / "box_ascii.ply").string();
  ASSERT_TRUE(SaveMeshPly(box, binary).ok());
  ASSERT_TRUE(SaveMeshPly(box, ascii, PlyEncoding::kAscii).ok());
  std::ifstream in(binary, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(AssimpMisreadsBinaryPly(bytes));
  auto reference = LoadMesh(ascii);
  ASSERT_TRUE(reference.ok()) << reference.status().message();
  for (bool isolate : {false, true}) {
    MeshLoadOptions options;
    options.isolate = isolate;
    auto loaded = LoadMesh(binary, options);
    ASSERT_TRUE(loaded.ok()) << loaded.status().message();
    ASSERT_EQ(loaded->vertices.size(), reference->vertices.size());
    ASSERT_EQ(loaded->triangles.size(), reference->triangles.size());
    for (size_t i = 0; i < loaded->vertices.size(); ++i) EXPECT_EQ(loaded->vertices[i], reference->vertices[i]) << i;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace perceptbench
