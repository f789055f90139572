#include "datasets/worlds/occupancy_grid.h"

#include <gtest/gtest.h>

#include <queue>
#include <set>

#include "tests/datasets/worlds/world_test_util.h"

namespace perceptbench::worlds {
namespace {

using testing::DefaultBuilding;
using testing::ShearedBuilding;

// True when the cell centre is inside a solid of the floor that meets the grid's height band.
bool CentreInObstacle(const Building& b, const OccupancyGrid& g, int ix, int iy, const OccupancyGridOptions& o) {
  const Eigen::Vector2d c = g.CellCentre(ix, iy);
  const Eigen::Vector2d uv = b.Unshear(Eigen::Vector3d(c.x(), c.y(), 0)).head<2>();
  for (const SolidPiece& s : b.solids) {
    if (s.floor != g.floor || s.box.max().z() < b.FloorZ(g.floor) + o.z_min_m ||
        s.box.min().z() > b.FloorZ(g.floor) + o.z_max_m) {
      continue;
    }
    if (Eigen::AlignedBox2d(s.box.min().head<2>(), s.box.max().head<2>()).contains(uv)) return true;
  }
  return false;
}

TEST(OccupancyGridTest, CellsAgreeWithWalls) {
  for (const Building* b : {&DefaultBuilding(), &ShearedBuilding()}) {
    for (int f = 0; f < b->params.num_floors; ++f) {
      const OccupancyGridOptions o;
      const OccupancyGrid g = MakeOccupancyGrid(*b, f, o);
      int free = 0, walls = 0;
      for (int iy = 0; iy < g.height; ++iy) {
        for (int ix = 0; ix < g.width; ++ix) {
          const bool obstacle = CentreInObstacle(*b, g, ix, iy, o);
          const bool in_room = b->RoomAt(f, g.CellCentre(ix, iy)) >= 0;
          if (obstacle) {
            ASSERT_EQ(g.at(ix, iy), OccupancyGrid::kOccupied) << ix << " " << iy;
            ++walls;
          } else if (!in_room) {
            ASSERT_EQ(g.at(ix, iy), OccupancyGrid::kUnknown) << ix << " " << iy;
          } else {
            // In a room and not in a wall: free, unless over the stairwell's opening in the slab.
            ASSERT_NE(g.at(ix, iy), OccupancyGrid::kUnknown);
            if (g.at(ix, iy) == OccupancyGrid::kFree) {
              ++free;
            } else {
              ASSERT_EQ(b->rooms[b->RoomAt(f, g.CellCentre(ix, iy))].type, RoomType::kStairwell);
            }
          }
        }
      }
      EXPECT_GT(free, walls);
      EXPECT_GT(walls, 1000);
    }
  }
}

TEST(OccupancyGridTest, DoorsAreFreeAndWindowSillsOccupied) {
  const Building& b = DefaultBuilding();
  std::vector<OccupancyGrid> grids;
  for (int f = 0; f < b.params.num_floors; ++f) grids.push_back(MakeOccupancyGrid(b, f));
  ASSERT_FALSE(b.windows.empty());
  int ix = 0, iy = 0;
  for (const Door& d : b.doors) {
    ASSERT_TRUE(grids[d.floor].CellOf(d.centre, &ix, &iy));
    EXPECT_EQ(grids[d.floor].at(ix, iy), OccupancyGrid::kFree) << "door " << d.id;
  }
  for (const Window& w : b.windows) {
    ASSERT_TRUE(grids[w.floor].CellOf(w.centre, &ix, &iy));
    EXPECT_EQ(grids[w.floor].at(ix, iy), OccupancyGrid::kOccupied) << "window " << w.id;
  }
}

TEST(OccupancyGridTest, EveryRoomIsReachableInTheGridFromTheCorridor) {
  for (const Building* b : {&DefaultBuilding(), &ShearedBuilding()}) {
    for (int f = 0; f < b->params.num_floors; ++f) {
      const OccupancyGrid g = MakeOccupancyGrid(*b, f);
      int sx = 0, sy = 0;
      const Room* corridor = nullptr;
      for (const Room& r : b->rooms) {
        if (r.floor == f && r.type == RoomType::kCorridor) corridor = &r;
      }
      ASSERT_NE(corridor, nullptr);
      ASSERT_TRUE(g.CellOf(corridor->centre, &sx, &sy));
      ASSERT_EQ(g.at(sx, sy), OccupancyGrid::kFree);
      std::vector<bool> seen(g.cells.size(), false);
      std::set<int> reached;
      std::queue<std::pair<int, int>> open;
      open.push({sx, sy});
      seen[sy * g.width + sx] = true;
      while (!open.empty()) {
        const auto [x, y] = open.front();
        open.pop();
        reached.insert(b->RoomAt(f, g.CellCentre(x, y)));
        const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= g.width || ny[k] >= g.height) continue;
          if (seen[ny[k] * g.width + nx[k]] || g.at(nx[k], ny[k]) != OccupancyGrid::kFree) continue;
          seen[ny[k] * g.width + nx[k]] = true;
          open.push({nx[k], ny[k]});
        }
      }
      for (const Room& r : b->rooms) {
        if (r.floor == f) {
          EXPECT_TRUE(reached.count(r.id)) << r.name;
        }
      }
    }
  }
}

TEST(OccupancyGridTest, FurnitureIsAnObstacleOnlyWhenAsked) {
  const Building& b = DefaultBuilding();
  OccupancyGridOptions with;
  with.include_furniture = true;
  const OccupancyGrid plain = MakeOccupancyGrid(b, 0), furnished = MakeOccupancyGrid(b, 0, with);
  int ix = 0, iy = 0, covered = 0;
  for (const WorldObject& o : b.objects) {
    if (o.floor != 0 || o.support >= 0) continue;
    ASSERT_TRUE(plain.CellOf(o.T_world_obj.translation().head<2>(), &ix, &iy));
    EXPECT_EQ(plain.at(ix, iy), OccupancyGrid::kFree) << o.id;
    EXPECT_EQ(furnished.at(ix, iy), OccupancyGrid::kOccupied) << o.id;
    ++covered;
  }
  EXPECT_GT(covered, 3);
}

}  // namespace
}  // namespace perceptbench::worlds
