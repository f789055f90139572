// Bad texture input through LoadMesh (mesh_loader.h, TextureFallback): a missing, empty, undecodable or
// over-large texture and a textured material on a mesh without UVs are each a warning naming the texture
// with the flat diffuse colour (kFlatColour), or an error naming the mesh file and the texture (kError);
// a non-power-of-two texture loads as it is. Mesh::Validate rejects a texture without uvs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "datasets/image_png.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

// A unit quad (two triangles) in `dir`/quad.obj whose material (Kd 0.2 0.4 0.6) names `texture`;
// with_uvs = false writes the faces without texture coordinates.
std::string WriteQuad(const fs::path& dir, const std::string& texture, bool with_uvs = true) {
  std::ofstream obj(dir / "quad.obj");
  obj << "mtllib quad.mtl\nusemtl paint\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  if (with_uvs) {
    obj << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
  } else {
    obj << "f 1 2 3\nf 1 3 4\n";
  }
  std::ofstream(dir / "quad.mtl") << "newmtl paint\nKd 0.2 0.4 0.6\nmap_Kd " << texture << "\n";
  return (dir / "quad.obj").string();
}

void WritePng(const fs::path& path, int width, int height) {
  RgbImage image(width, height, 3);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) image.at(u, v, 0) = static_cast<uint8_t>(u < width / 2 ? 255 : 0);
  }
  std::ofstream(path, std::ios::binary) << EncodeRgbPng(image).value();
}

struct BadCase {
  const char* name;
  std::string expected;  // in the warning and in the error
  MeshLoadOptions options;
};

// Each case loaded twice: kFlatColour gives the untextured quad in its diffuse colour and one warning
// naming the texture; kError fails with the mesh file and the texture in the message.
void ExpectFlatColourOrError(const std::string& obj, const BadCase& c) {
  MeshLoadOptions flat = c.options;
  MeshLoadInfo info;
  auto loaded = LoadMesh(obj, flat, &info);
  ASSERT_TRUE(loaded.ok()) << c.name << ": " << loaded.status().message();
  EXPECT_EQ(loaded->texture, nullptr) << c.name;
  EXPECT_TRUE(loaded->uvs.empty()) << c.name;
  ASSERT_FALSE(loaded->colors.empty()) << c.name;
  EXPECT_NEAR(loaded->colors[0].y(), 0.4f, 1e-6) << c.name << ": the material's diffuse colour";
  ASSERT_EQ(info.warnings.size(), 1u) << c.name;
  EXPECT_NE(info.warnings[0].find(c.expected), std::string::npos) << c.name << ": " << info.warnings[0];
  EXPECT_NE(info.warnings[0].find("using the diffuse colour"), std::string::npos) << info.warnings[0];

  MeshLoadOptions strict = c.options;
  strict.texture_fallback = TextureFallback::kError;
  const Status error = LoadMesh(obj, strict).status();
  EXPECT_EQ(error.code(), StatusCode::kInvalidInput) << c.name;
  EXPECT_EQ(error.message().rfind(obj, 0), 0u) << c.name << ": " << error.message();
  EXPECT_NE(error.message().find(c.expected), std::string::npos) << c.name << ": " << error.message();
}

TEST(BadTextureTest, UnusableTexturesAreAFlatColourOrAnErrorNamingTheFile) {
  const fs::path dir = test_support::FreshTempDir("bad_texture");
  {
    SCOPED_TRACE("missing");
    const fs::path d = dir / "missing";
    fs::create_directories(d);
    ExpectFlatColourOrError(WriteQuad(d, "absent.png"), {"missing", (d / "absent.png").string() + "' not found", {}});
  }
  {
    SCOPED_TRACE("empty");
    const fs::path d = dir / "empty";
    fs::create_directories(d);
    std::ofstream(d / "empty.png").close();
    ExpectFlatColourOrError(WriteQuad(d, "empty.png"), {"empty", (d / "empty.png").string() + "' is an empty file", {}});
  }
  {
    SCOPED_TRACE("undecodable");
    const fs::path d = dir / "corrupt";
    fs::create_directories(d);
    std::ofstream(d / "corrupt.png") << "this is not a PNG";
    ExpectFlatColourOrError(WriteQuad(d, "corrupt.png"),
                            {"undecodable", (d / "corrupt.png").string() + " could not be decoded", {}});
  }
  {
    SCOPED_TRACE("huge");
    const fs::path d = dir / "huge";
    fs::create_directories(d);
    WritePng(d / "big.png", 64, 32);
    MeshLoadOptions small;
    small.max_texture_pixels = 1000;  // 64 x 32 = 2048 texels is over it
    ExpectFlatColourOrError(WriteQuad(d, "big.png"),
                            {"huge", (d / "big.png").string() + " (64x32) exceeds max_texture_pixels", small});
  }
  {
    SCOPED_TRACE("no uvs");
    const fs::path d = dir / "no_uvs";
    fs::create_directories(d);
    WritePng(d / "paint.png", 8, 8);
    ExpectFlatColourOrError(WriteQuad(d, "paint.png", /*with_uvs=*/false),
                            {"no uvs", "names texture 'paint.png' but the mesh has no texture coordinates", {}});
  }
}

TEST(BadTextureTest, NonPowerOfTwoTexturesLoadAsTheyAre) {
  const fs::path dir = test_support::FreshTempDir("npot_texture");
  WritePng(dir / "npot.png", 37, 23);
  MeshLoadOptions strict;
  strict.texture_fallback = TextureFallback::kError;
  MeshLoadInfo info;
  auto loaded = LoadMesh(WriteQuad(dir, "npot.png"), strict, &info);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  ASSERT_NE(loaded->texture, nullptr);
  EXPECT_EQ(loaded->texture->width, 37);
  EXPECT_EQ(loaded->texture->height, 23);
  EXPECT_EQ(loaded->uvs.size(), loaded->vertices.size());
  EXPECT_TRUE(info.warnings.empty());
}

TEST(BadTextureTest, MeshValidateRejectsATextureWithoutUvsAndAMalformedTexture) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  m.texture = std::make_shared<RgbImage>(4, 4, 3);
  const Status no_uvs = m.Validate();
  EXPECT_EQ(no_uvs.code(), StatusCode::kInvalidInput);
  EXPECT_NE(no_uvs.message().find("texture but no uvs"), std::string::npos) << no_uvs.message();
  m.uvs = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_TRUE(m.Validate().ok());
  auto empty = std::make_shared<RgbImage>();
  m.texture = empty;
  const Status zero = m.Validate();
  EXPECT_EQ(zero.code(), StatusCode::kInvalidInput);
  EXPECT_NE(zero.message().find("texture is 0x0"), std::string::npos) << zero.message();
}

TEST(BadTextureTest, AnUnknownFallbackIsAnInvalidOption) {
  MeshLoadOptions options;
  options.texture_fallback = static_cast<TextureFallback>(7);
  EXPECT_NE(options.Validate().message().find("texture_fallback"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench
