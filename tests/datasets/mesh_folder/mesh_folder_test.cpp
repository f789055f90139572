// LoadMeshFolder on folders the tests write with the project's PLY writer: id mapping, units and up axis
// from the sidecar, the model frame, and the errors that name the path.
#include "datasets/mesh_folder/mesh_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

class MeshFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_mesh_folder_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A box of sides (x, y, z) in file units, written as PLY.
  void Box(const fs::path& path, double x, double y, double z) {
    fs::create_directories(path.parent_path());
    ASSERT_TRUE(SaveMeshPly(procedural::MakeBox(x, y, z), path.string()).ok());
  }
  void Write(const fs::path& path, const std::string& text) { ASSERT_TRUE(WriteFileAtomic(path.string(), text).ok()); }
  fs::path dir_;
};

TEST(MapNamesToIdsTest, SnakeCaseWithNumericSuffixOnCollision) {
  EXPECT_EQ(MapNamesToIds({"Coffee Mug (2)", "coffee-mug 2", "__", "Ünïcode", "a"}),
            (std::vector<std::string>{"coffee_mug_2", "coffee_mug_2_2", "model", "n_code", "a"}));
}

TEST_F(MeshFolderTest, SidecarUnitsUpAxisAndCategoryGiveTheModelFrame) {
  Box(dir_ / "Tall Box.ply", 10, 20, 40);            // cm, +z up: 0.1 x 0.2 x 0.4 m
  Box(dir_ / "Lying" / "any name.ply", 100, 300, 50);  // mm, +y up: 0.3 m tall after rotation
  Write(dir_ / "models.yaml",
        "units: centimetres\nmodels:\n  Tall Box: {category: box}\n  Lying: {units: millimetres, up_axis: +y, category: box}\n");
  auto folder = LoadMeshFolder(dir_.string());
  ASSERT_TRUE(folder.ok()) << folder.status().message();
  ASSERT_EQ(folder->models.size(), 2u);
  const MeshFolderModel& lying = folder->models[0];
  const MeshFolderModel& tall = folder->models[1];
  EXPECT_EQ(lying.model.id, "lying");
  EXPECT_EQ(tall.model.id, "tall_box");
  EXPECT_EQ(tall.model.category, "box");
  EXPECT_EQ(lying.units, "millimetres");
  const Eigen::AlignedBox3f b = lying.model.mesh->Bounds();
  EXPECT_NEAR(b.sizes().z(), 0.3, 1e-5);  // file +y is up
  EXPECT_NEAR(b.sizes().y(), 0.05, 1e-5);
  EXPECT_NEAR(b.center().norm(), 0.0, 1e-6);
  EXPECT_NEAR(tall.model.mesh->Bounds().sizes().z(), 0.4, 1e-5);
  EXPECT_TRUE(tall.warning.empty() && lying.warning.empty());
}

TEST_F(MeshFolderTest, DefaultMetresOnACentimetreModelWarnsWithCentimetres) {
  Box(dir_ / "crate.ply", 30, 20, 20);
  Box(dir_ / "pebble.ply", 0.03, 0.02, 0.02);
  auto folder = LoadMeshFolder(dir_.string());
  ASSERT_TRUE(folder.ok()) << folder.status().message();
  EXPECT_NE(folder->models[0].warning.find("model 'crate'"), std::string::npos);
  EXPECT_NE(folder->models[0].warning.find("it looks like centimetres (0.3 m)"), std::string::npos)
      << folder->models[0].warning;
  EXPECT_EQ(folder->models[0].model.category, "crate");  // category defaults to the id
  EXPECT_TRUE(folder->models[1].warning.empty());
}

// An OBJ whose material names a texture that is not there: by default the model is read in its flat
// diffuse colour and its warning (the dataset_models row) says so; `textures: error` (for every model or
// for one) makes it an error naming the texture.
TEST_F(MeshFolderTest, AMissingTextureIsAFlatColourWarningOrAnErrorBySidecar) {
  fs::create_directories(dir_ / "Label");
  Write(dir_ / "Label" / "label.obj",
        "mtllib label.mtl\nusemtl paint\nv 0 0 0\nv 0.1 0 0\nv 0.1 0.1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf 1/1 2/2 3/3\n");
  Write(dir_ / "Label" / "label.mtl", "newmtl paint\nKd 0.5 0.5 0.5\nmap_Kd label.png\n");
  auto flat = LoadMeshFolder(dir_.string());
  ASSERT_TRUE(flat.ok()) << flat.status().message();
  ASSERT_EQ(flat->models.size(), 1u);
  EXPECT_EQ(flat->models[0].model.mesh->texture, nullptr);
  EXPECT_NE(flat->models[0].warning.find("label.png' not found; using the diffuse colour"), std::string::npos)
      << flat->models[0].warning;
  for (const char* sidecar : {"textures: error\n", "models:\n  Label: {textures: error}\n"}) {
    Write(dir_ / "models.yaml", sidecar);
    const Status error = LoadMeshFolder(dir_.string()).status();
    EXPECT_EQ(error.code(), StatusCode::kInvalidInput) << sidecar;
    EXPECT_NE(error.message().find("label.obj"), std::string::npos) << error.message();
    EXPECT_NE(error.message().find("label.png' not found"), std::string::npos) << error.message();
  }
  Write(dir_ / "models.yaml", "textures: grey\n");
  EXPECT_NE(LoadMeshFolder(dir_.string()).status().message().find("textures: expected flat_colour or error"),
            std::string::npos);
}

TEST_F(MeshFolderTest, ErrorsNameThePath) {
  auto empty = LoadMeshFolder(dir_.string());
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.status().message().rfind(dir_.string() + ": no mesh files", 0), 0u) << empty.status().message();

  auto relative = LoadMeshFolder("surely/not/here");
  ASSERT_FALSE(relative.ok());
  EXPECT_NE(relative.status().message().find("surely/not/here"), std::string::npos) << relative.status().message();

  Write(dir_ / "broken.obj", "v 0 0 0\nf 1 2 3\n");
  auto broken = LoadMeshFolder(dir_.string());
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message().find((dir_ / "broken.obj").string()), std::string::npos) << broken.status().message();
  fs::remove(dir_ / "broken.obj");

  Box(dir_ / "two" / "a.ply", 0.1, 0.1, 0.1);
  Box(dir_ / "two" / "b.ply", 0.1, 0.1, 0.1);
  auto two = LoadMeshFolder(dir_.string());
  ASSERT_FALSE(two.ok());
  EXPECT_NE(two.status().message().find((dir_ / "two").string() + ": sub-folder holds 2 mesh files"), std::string::npos)
      << two.status().message();
  fs::remove(dir_ / "two" / "b.ply");

  Write(dir_ / "models.yaml", "units: furlongs\n");
  auto units = LoadMeshFolder(dir_.string());
  ASSERT_FALSE(units.ok());
  EXPECT_NE(units.status().message().find((dir_ / "models.yaml").string() + ":1:8: units: expected metres"),
            std::string::npos)
      << units.status().message();
  Write(dir_ / "models.yaml", "models:\n  two: {colour: red}\n");
  auto key = LoadMeshFolder(dir_.string());
  ASSERT_FALSE(key.ok());
  EXPECT_NE(key.status().message().find(":2:9: unknown key 'colour'"), std::string::npos) << key.status().message();
}

}  // namespace
}  // namespace perceptbench
