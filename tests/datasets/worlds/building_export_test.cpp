#include "datasets/worlds/building_export.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "tests/datasets/worlds/world_test_util.h"

namespace perceptbench::worlds {
namespace {

using testing::DefaultBuilding;

std::string TempDir(const std::string& name) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("pb_worlds_" + name)).string();
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(BuildingExportTest, WritesEveryFileAndTheJsonDescribesTheBuilding) {
  const Building& b = DefaultBuilding();
  const std::string dir = TempDir("export");
  ASSERT_TRUE(ExportBuilding(b, dir).ok());
  for (const char* f : {"building.ply", "building.json", "planes_only.ply", "planes_only.json", "floor_0.pgm",
                        "floor_0.yaml", "floor_1.pgm", "floor_1.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(ReadFile(dir + "/building.json").value());
  EXPECT_EQ(j["rooms"].size(), b.rooms.size());
  EXPECT_EQ(j["doors"].size(), b.doors.size());
  EXPECT_EQ(j["connectivity"].size(), b.doors.size() + b.stairs.size());
  EXPECT_EQ(j["objects"].size(), b.objects.size());
  EXPECT_EQ(j["objects"][0]["T_world_obj"].size(), 16u);
  for (const auto& r : j["rooms"]) EXPECT_TRUE(r["type"].is_string());
  for (const char* label : {"wall", "floor", "ceiling", "door", "window", "stairs"}) {
    EXPECT_GT(j["label_counts"].value(label, 0), 0) << label;
  }
  std::filesystem::remove_all(dir);
}

TEST(BuildingExportTest, PlanesOnlyModelHoldsNoStairsOrObjects) {
  const Building& b = DefaultBuilding();
  const Mesh planes = StructureMesh(b, true), full = BuildingMesh(b);
  EXPECT_TRUE(planes.Validate().ok());
  EXPECT_TRUE(full.Validate().ok());
  size_t stairs = 0;
  for (const Surface& s : b.surfaces) stairs += s.label == SurfaceLabel::kStairs;
  EXPECT_EQ(planes.triangles.size(), 2 * (b.surfaces.size() - stairs));
  EXPECT_GT(full.triangles.size(), planes.triangles.size() + 2 * stairs);
  const nlohmann::json j = nlohmann::json::parse(PlanesJson(b));
  EXPECT_EQ(j["planes"].size(), b.surfaces.size() - stairs);
  for (const auto& p : j["planes"]) EXPECT_NE(p["label"], "stairs");
}

TEST(BuildingExportTest, MapServerYamlHasEveryFieldAndReadsBackExactly) {
  const Building& b = DefaultBuilding();
  const std::string dir = TempDir("map");
  std::filesystem::create_directories(dir);
  const OccupancyGrid g = MakeOccupancyGrid(b, 1);
  ASSERT_TRUE(WriteMapServer(g, dir, "floor_1").ok());
  const YAML::Node y = YAML::LoadFile(dir + "/floor_1.yaml");
  EXPECT_EQ(y["image"].as<std::string>(), "floor_1.pgm");
  EXPECT_EQ(y["mode"].as<std::string>(), "trinary");
  EXPECT_DOUBLE_EQ(y["resolution"].as<double>(), 0.05);
  ASSERT_EQ(y["origin"].size(), 3u);
  EXPECT_DOUBLE_EQ(y["origin"][0].as<double>(), g.origin.x());
  EXPECT_DOUBLE_EQ(y["origin"][1].as<double>(), g.origin.y());
  EXPECT_DOUBLE_EQ(y["origin"][2].as<double>(), 0.0);
  EXPECT_EQ(y["negate"].as<int>(), 0);
  EXPECT_DOUBLE_EQ(y["occupied_thresh"].as<double>(), 0.65);
  EXPECT_DOUBLE_EQ(y["free_thresh"].as<double>(), 0.196);
  const Result<OccupancyGrid> back = ReadMapServer(dir + "/floor_1.yaml");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->width, g.width);
  EXPECT_EQ(back->height, g.height);
  EXPECT_EQ(back->origin, g.origin);
  EXPECT_EQ(back->cells, g.cells);
  // The PGM's first row is the top of the map (highest y).
  const std::string pgm = ReadFile(dir + "/floor_1.pgm").value();
  const size_t header = pgm.size() - static_cast<size_t>(g.width) * g.height;
  const int8_t top_left = g.at(0, g.height - 1);
  EXPECT_EQ(static_cast<unsigned char>(pgm[header]), top_left == OccupancyGrid::kUnknown ? 205 : top_left == 0 ? 254 : 0);
  std::filesystem::remove_all(dir);
}

TEST(BuildingExportTest, MalformedMapServerYamlNamesTheFileAndKey) {
  const std::string dir = TempDir("bad_map");
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(WriteFileAtomic(dir + "/m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                               "free_thresh: 0.196\n").ok());
  const Result<OccupancyGrid> r = ReadMapServer(dir + "/m.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), dir + "/m.yaml: missing key 'occupied_thresh'");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace perceptbench::worlds
