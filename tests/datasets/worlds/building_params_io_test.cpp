#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "datasets/worlds/building.h"
#include "tests/support/test_support.h"

namespace perceptbench::worlds {
namespace {

std::string ParseError(const std::string& text) {
  const Result<BuildingParams> p = ParseBuildingParams(text, "b.yaml");
  return p.ok() ? "" : p.status().message();
}

TEST(BuildingParamsIoTest, YamlAndJsonOverrideTheDefaults) {
  const BuildingParams y =
      ParseBuildingParams("num_floors: 3\ncells_x: 5\ncells_y: 5\nfurnished: false\ncooccurrence:\n"
                          "  - {room_type: kitchen, object_class: bowl, weight: 2.5}\n",
                          "b.yaml")
          .value();
  EXPECT_EQ(y.num_floors, 3);
  EXPECT_EQ(y.cells_x, 5);
  EXPECT_FALSE(y.furnished);
  ASSERT_EQ(y.cooccurrence.size(), 1u);
  EXPECT_EQ(y.cooccurrence[0].weight, 2.5);
  EXPECT_EQ(y.cell_size_m, BuildingParams{}.cell_size_m);
  const BuildingParams j = ParseBuildingParams("{\"cross_wall_angle_deg\": 75.0}", "b.json").value();
  EXPECT_EQ(j.cross_wall_angle_deg, 75.0);
  EXPECT_TRUE(ParseBuildingParams("", "empty.yaml").ok());
}

TEST(BuildingParamsIoTest, BadParamsNameTheFileAndTheKey) {
  EXPECT_EQ(ParseError("cells_y: 2\n").rfind("b.yaml: cells_y:", 0), 0u) << ParseError("cells_y: 2\n");
  EXPECT_EQ(ParseError("cell_size: 4\n").rfind("b.yaml: cell_size: unknown key", 0), 0u) << ParseError("cell_size: 4\n");
  EXPECT_EQ(ParseError("cells_x: many\n").rfind("b.yaml: cells_x:", 0), 0u) << ParseError("cells_x: many\n");
  // Laid out only on the grid: a stairwell too shallow for the rise names the key that decides it.
  EXPECT_EQ(ParseError("cell_size_m: 2.5\n").rfind("b.yaml: cell_size_m:", 0), 0u) << ParseError("cell_size_m: 2.5\n");
  EXPECT_EQ(ParseError("stair_landing_m: 9\n").rfind("b.yaml: stair_landing_m: leaves no run", 0), 0u)
      << ParseError("stair_landing_m: 9\n");
  EXPECT_EQ(ParseError("cooccurrence:\n  - {object_class: car}\n").rfind("b.yaml: cooccurrence[0].object_class:", 0), 0u)
      << ParseError("cooccurrence:\n  - {object_class: car}\n");
  EXPECT_EQ(ParseError("- 1\n- 2\n"), "b.yaml: expected a mapping of building params");
  EXPECT_EQ(ParseError("cells_x: [1,\n").rfind("b.yaml:", 0), 0u);
}

TEST(BuildingParamsIoTest, ReadsAFileAndNamesAMissingOne) {
  const std::filesystem::path dir = test_support::FreshTempDir("building_params_io");
  std::ofstream(dir / "b.yaml") << "num_floors: 1\n";
  EXPECT_EQ(ReadBuildingParams((dir / "b.yaml").string()).value().num_floors, 1);
  const Result<BuildingParams> missing = ReadBuildingParams((dir / "none.yaml").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("none.yaml: cannot open"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::worlds
