// Textured OBJ + MTL + texture through LoadMesh: a procedural product written by the test, and the
// textured YCB objects of the data root.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include "datasets/core/data_root.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/textures/product_texture.h"
#include "tests/support/textured_obj.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

// Position and uv rounded to 10 um and 1e-5: a vertex's identity across a save / load.
std::tuple<long, long, long, long, long> Key(const Eigen::Vector3f& p, const Eigen::Vector2f& uv) {
  return {std::lround(p.x() * 1e5), std::lround(p.y() * 1e5), std::lround(p.z() * 1e5), std::lround(uv.x() * 1e5),
          std::lround(uv.y() * 1e5)};
}

TEST(TexturedObjTest, ProductBoxRoundTripsItsUvsAndTexture) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pb_textured_obj";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto box = textures::ApplyProductTexture(procedural::MakeCadModel("box", 2, 7).value(), {}, 11);
  ASSERT_TRUE(box.ok()) << box.status().message();
  const Mesh& original = *box->mesh;
  test_support::WriteTexturedObj(original, dir, "product", "product_texture.png");
  MeshLoadInfo info;
  auto loaded = LoadMesh((dir / "product.obj").string(), {}, &info);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  ASSERT_TRUE(loaded->texture) << "warnings: " << (info.warnings.empty() ? "" : info.warnings[0]);
  EXPECT_NE(info.texture.find("product_texture.png"), std::string::npos);
  EXPECT_EQ(loaded->texture->width, original.texture->width);
  EXPECT_EQ(loaded->texture->height, original.texture->height);
  EXPECT_EQ(loaded->texture->data, original.texture->data) << "PNG is lossless";
  ASSERT_EQ(loaded->uvs.size(), loaded->vertices.size());
  EXPECT_EQ(loaded->triangles.size(), original.triangles.size());
  std::set<std::tuple<long, long, long, long, long>> keys;
  for (size_t i = 0; i < original.vertices.size(); ++i) keys.insert(Key(original.vertices[i], original.uvs[i]));
  int unknown = 0;
  for (size_t i = 0; i < loaded->vertices.size(); ++i) unknown += !keys.count(Key(loaded->vertices[i], loaded->uvs[i]));
  EXPECT_EQ(unknown, 0) << "every loaded (position, uv) pair is one of the written ones";
}

TEST(TexturedObjTest, TexturedYcbObjectsLoadWithUvsInsideTheirTexture) {
  for (const std::string name : {"YcbBanana", "YcbScissors"}) {
    SCOPED_TRACE(name);
    auto path = FindDataPath("ycb/" + name + "/textured_simple_reoriented.obj");
    if (!path.ok()) GTEST_SKIP() << path.status().message();
    MeshLoadInfo info;
    auto mesh = LoadMesh(*path, {}, &info);
    ASSERT_TRUE(mesh.ok()) << mesh.status().message();
    ASSERT_TRUE(mesh->texture);
    EXPECT_NE(info.texture.find("texture_map.png"), std::string::npos);
    EXPECT_GE(mesh->texture->width, 1024);
    ASSERT_EQ(mesh->uvs.size(), mesh->vertices.size());
    // Nearest texel at every vertex's uv (OBJ convention: v = 0 is the bottom row); the banana is yellow.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector2f& uv : mesh->uvs) {
      ASSERT_TRUE(uv.x() >= 0 && uv.x() <= 1 && uv.y() >= 0 && uv.y() <= 1) << uv.transpose();
      const int u = std::min(mesh->texture->width - 1, int(uv.x() * mesh->texture->width));
      const int v = std::min(mesh->texture->height - 1, int((1 - uv.y()) * mesh->texture->height));
      for (int c = 0; c < 3; ++c) mean[c] += mesh->texture->at(u, v, c);
    }
    mean /= double(mesh->uvs.size());
    if (name == "YcbBanana") {
      EXPECT_GT(mean.x(), 1.5 * mean.z()) << mean.transpose();
      EXPECT_GT(mean.y(), 1.5 * mean.z()) << mean.transpose();
    }
  }
}

}  // namespace
}  // namespace perceptbench
