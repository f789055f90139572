#include "datasets/worlds/building.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <queue>
#include <set>

#include "datasets/core/params_codec.h"
#include "datasets/worlds/building_export.h"
#include "tests/datasets/worlds/world_test_util.h"

namespace perceptbench::worlds {
namespace {

using testing::DefaultBuilding;
using testing::InsideSolid;
using testing::ShearedBuilding;

std::string ErrorOf(const BuildingParams& p) {
  const Result<Building> b = GenerateBuilding(p, 1);
  return b.ok() ? "" : b.status().message();
}

TEST(BuildingTest, SameSeedSameBuildingOtherSeedOther) {
  const std::string a = BuildingJson(GenerateBuilding(BuildingParams{}, 7).value());
  EXPECT_EQ(a, BuildingJson(DefaultBuilding()));
  EXPECT_NE(a, BuildingJson(GenerateBuilding(BuildingParams{}, 8).value()));
}

TEST(BuildingTest, ParamsThatCannotBeLaidOutNameTheKey) {
  BuildingParams p;
  p.cells_y = 2;
  EXPECT_EQ(ErrorOf(p).rfind("cells_y:", 0), 0u) << ErrorOf(p);
  p = BuildingParams{};
  p.cell_size_m = 2.5;  // the stairwell is too short for a 3 m rise
  EXPECT_EQ(ErrorOf(p).rfind("cell_size_m:", 0), 0u) << ErrorOf(p);
  p.num_floors = 1;  // no stairs: fits
  EXPECT_EQ(ErrorOf(p), "");
  p = BuildingParams{};
  p.door_height_m = 2.9;
  EXPECT_EQ(ErrorOf(p).rfind("door_height_m:", 0), 0u) << ErrorOf(p);
  p = BuildingParams{};
  p.cooccurrence.push_back({RoomType::kOffice, "car", 1.0});
  EXPECT_EQ(ErrorOf(p).rfind("cooccurrence[23].object_class:", 0), 0u) << ErrorOf(p);
}

TEST(BuildingTest, ParamsRoundTripThroughJsonAndRejectUnknownKeys) {
  BuildingParams p;
  p.cross_wall_angle_deg = 75.0;
  p.cooccurrence = {{RoomType::kKitchen, "bowl", 2.0}};
  const nlohmann::json j = params::ToJson(p);
  const Result<BuildingParams> back = params::FromJson<BuildingParams>(j);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(params::ToJson(back.value()), j);
  const Result<BuildingParams> bad = params::FromJson<BuildingParams>(nlohmann::json{{"cell_size", 4.0}});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message().rfind("cell_size: unknown key", 0), 0u) << bad.status().message();
}

TEST(BuildingTest, EveryRoomIsReachableThroughDoorsAndStairs) {
  for (const Building* b : {&DefaultBuilding(), &ShearedBuilding()}) {
    std::vector<std::vector<int>> adj(b->rooms.size());
    for (const Connection& c : b->connections) {
      ASSERT_GE(c.room_a, 0);
      ASSERT_GE(c.room_b, 0);
      adj[c.room_a].push_back(c.room_b);
      adj[c.room_b].push_back(c.room_a);
    }
    std::vector<bool> seen(b->rooms.size(), false);
    std::queue<int> open;
    open.push(0);
    seen[0] = true;
    while (!open.empty()) {
      const int r = open.front();
      open.pop();
      for (int n : adj[r]) {
        if (!seen[n]) open.push(n), seen[n] = true;
      }
    }
    for (const Room& r : b->rooms) EXPECT_TRUE(seen[r.id]) << r.name;
    EXPECT_EQ(b->stairs.size(), static_cast<size_t>(b->params.num_floors - 1));
  }
}

TEST(BuildingTest, RoomsHaveTypesAndEveryFloorHasOneCorridor) {
  const Building& b = DefaultBuilding();
  std::vector<int> corridors(b.params.num_floors, 0);
  for (const Room& r : b.rooms) {
    EXPECT_FALSE(RoomTypeName(r.type).empty());
    if (r.type == RoomType::kCorridor) ++corridors[r.floor];
  }
  for (int c : corridors) EXPECT_EQ(c, 1);
}

TEST(BuildingTest, SurfacesArePlanarQuadsWithUnitOutwardNormals) {
  for (const Building* b : {&DefaultBuilding(), &ShearedBuilding()}) {
    for (const Surface& s : b->surfaces) {
      EXPECT_NEAR(s.normal.norm(), 1.0, 1e-12);
      for (const auto& c : s.corners) EXPECT_NEAR(s.normal.dot(c - s.corners[0]), 0.0, 1e-9);
    }
  }
}

TEST(BuildingTest, WallsAreManhattanByDefaultAndTiltedOnRequest) {
  // Default: every wall normal is +-x, +-y or +-z. At 70 degrees some cross-wall faces make 70 (or
  // 110) degrees with the corridor direction.
  for (const Surface& s : DefaultBuilding().surfaces) {
    EXPECT_NEAR(s.normal.cwiseAbs().maxCoeff(), 1.0, 1e-12);
  }
  bool tilted = false;
  for (const Surface& s : ShearedBuilding().surfaces) {
    if (s.label != SurfaceLabel::kWall || std::abs(s.normal.z()) > 1e-9) continue;
    const Eigen::Vector2d along(-s.normal.y(), s.normal.x());
    const double deg = std::acos(std::abs(along.x())) * 180.0 / 3.14159265358979323846;
    EXPECT_TRUE(std::abs(deg) < 1e-6 || std::abs(deg - 70.0) < 1e-6 || std::abs(deg - 90.0) < 1e-6) << deg;
    tilted = tilted || std::abs(deg - 70.0) < 1e-6;
  }
  EXPECT_TRUE(tilted);
}

TEST(BuildingTest, NoObjectIsInsideAWallOrOutsideItsRoom) {
  for (const Building* b : {&DefaultBuilding(), &ShearedBuilding()}) {
    ASSERT_GT(b->objects.size(), 10u);
    for (const WorldObject& o : b->objects) {
      const Mesh& mesh = *b->models.at(o.model_id).mesh;
      for (const auto& v : mesh.vertices) {
        const Eigen::Vector3d p = o.T_world_obj * v.cast<double>();
        ASSERT_FALSE(InsideSolid(*b, p)) << o.id << " (" << o.label << ") at " << p.transpose();
        ASSERT_EQ(b->RoomAt(o.floor, p.head<2>()), o.room) << o.id;
        ASSERT_GE(p.z(), b->FloorZ(o.floor) - 1e-6);
        ASSERT_LE(p.z(), b->FloorZ(o.floor) + b->params.ceiling_height_m);
      }
    }
  }
}

TEST(BuildingTest, ObjectsFollowTheCooccurrenceTable) {
  BuildingParams p;
  p.num_floors = 1;
  p.room_types = {{RoomType::kOffice, 1.0}, {RoomType::kKitchen, 1.0}};
  p.cooccurrence = {{RoomType::kOffice, "mug", 1.0}, {RoomType::kKitchen, "bowl", 2.0}, {RoomType::kKitchen, "plate", 1.0}};
  const Building b = GenerateBuilding(p, 3).value();
  std::set<std::string> office, kitchen;
  for (const WorldObject& o : b.objects) {
    if (o.support < 0) continue;
    EXPECT_EQ(b.objects[o.support].room, o.room);
    (b.rooms[o.room].type == RoomType::kOffice ? office : kitchen).insert(o.label);
  }
  EXPECT_EQ(office, (std::set<std::string>{"mug"}));
  EXPECT_EQ(kitchen, (std::set<std::string>{"bowl", "plate"}));
}

TEST(BuildingTest, ObjectsRestOnTheirSupports) {
  const Building& b = DefaultBuilding();
  int on_support = 0;
  for (const WorldObject& o : b.objects) {
    if (o.support < 0) continue;
    ++on_support;
    double min_z = 1e9;
    for (const auto& v : b.models.at(o.model_id).mesh->vertices) min_z = std::min(min_z, (o.T_world_obj * v.cast<double>()).z());
    // Tops of the furniture kinds: 0.74 (desk), 0.75 (table), 0.9 (counter), shelf boards 0.02..1.8.
    EXPECT_GT(min_z, b.FloorZ(o.floor) + 0.015) << o.id;
  }
  EXPECT_GT(on_support, 5);
}

}  // namespace
}  // namespace perceptbench::worlds
