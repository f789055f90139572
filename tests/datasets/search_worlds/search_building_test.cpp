// A search world as a one-room Worlds building: every occupied grid cell is in exactly one wall box,
// quads face where their normals say, and each candidate is a textured product resting on its stand.
#include "datasets/search_worlds/search_building.h"

#include <gtest/gtest.h>

#include <set>

namespace perceptbench::search_worlds {
namespace {

// The seeded world of `seed` with n objects, one viewpoint each.
Result<SearchWorld> WorldWithObjects(int n, uint64_t seed) {
  SearchWorldParams p;
  p.num_objects = n;
  p.viewpoints_per_object = 1;
  return MakeSearchWorld(p, seed);
}

TEST(SearchBuildingTest, OccupiedBoxesCoverEveryOccupiedCellOnceAndNoFreeCell) {
  Result<SearchWorld> world = WorldWithObjects(3, 4);
  ASSERT_TRUE(world.ok()) << world.status().message();
  const worlds::OccupancyGrid& g = world->grid;
  std::vector<int> covered(g.cells.size(), 0);
  const std::vector<CellBox> boxes = OccupiedBoxes(g);
  for (const CellBox& b : boxes) {
    ASSERT_LT(b.x0, b.x1);
    ASSERT_LT(b.y0, b.y1);
    for (int y = b.y0; y < b.y1; ++y) {
      for (int x = b.x0; x < b.x1; ++x) ++covered[size_t(y) * g.width + x];
    }
  }
  int occupied = 0;
  for (size_t i = 0; i < g.cells.size(); ++i) {
    const bool is_occupied = g.cells[i] == worlds::OccupancyGrid::kOccupied;
    occupied += is_occupied ? 1 : 0;
    EXPECT_EQ(covered[i], is_occupied ? 1 : 0) << "cell " << i;
  }
  EXPECT_GT(occupied, 0);
  EXPECT_LT(boxes.size(), size_t(occupied) / 10) << "runs are merged into boxes";
}

TEST(SearchBuildingTest, ProductsRestOnTheirStandsAndQuadsFaceTheirNormals) {
  Result<SearchWorld> world = WorldWithObjects(4, 5);
  ASSERT_TRUE(world.ok()) << world.status().message();
  SearchBuildingParams bp;
  Result<SearchBuilding> made = MakeSearchBuilding(*world, bp);
  ASSERT_TRUE(made.ok()) << made.status().message();
  const worlds::Building& b = made->building;
  ASSERT_EQ(b.rooms.size(), 1u);
  EXPECT_EQ(b.RoomAt(0, world->start), 0);
  ASSERT_EQ(made->object_of_candidate.size(), 4u);
  std::set<std::string> models;
  for (size_t i = 0; i < 4; ++i) {
    const worlds::WorldObject& o = b.objects.at(made->object_of_candidate[i]);
    const CadModel& model = b.models.at(o.model_id);
    models.insert(o.model_id);
    EXPECT_EQ(o.label, "box");
    ASSERT_NE(model.mesh->texture, nullptr) << o.model_id;
    ASSERT_GE(o.support, 0);
    EXPECT_EQ(b.objects[o.support].model_id, "stand");
    // The product's lowest vertex is on the stand's top; its centre is above the candidate's position.
    double lowest = 1e9;
    for (const auto& v : model.mesh->vertices) lowest = std::min(lowest, (o.T_world_obj * v.cast<double>()).z());
    EXPECT_NEAR(lowest, bp.stand_height_m, 1e-5) << o.model_id;
    EXPECT_NEAR(made->centres[i].x(), world->objects[i].x(), 0.2);
    EXPECT_NEAR(made->centres[i].y(), world->objects[i].y(), 0.2);
    EXPECT_GT(made->centres[i].z(), bp.stand_height_m);
  }
  EXPECT_EQ(models.size(), 4u) << "every candidate its own product";
  int floors = 0;
  for (const worlds::Surface& s : b.surfaces) {
    const Eigen::Vector3d n = (s.corners[1] - s.corners[0]).cross(s.corners[2] - s.corners[1]);
    EXPECT_GT(n.dot(s.normal), 0) << "corners counter-clockwise seen from the normal's side";
    floors += s.label == worlds::SurfaceLabel::kFloor ? 1 : 0;
  }
  EXPECT_EQ(floors, 1);
  EXPECT_EQ(b.surfaces.size(), 1 + 5 * OccupiedBoxes(world->grid).size());
}

}  // namespace
}  // namespace perceptbench::search_worlds
