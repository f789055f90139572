// The planar laser (renderers/sensors/laser_scan.h) in a building agrees with its occupancy grid.
#include <gtest/gtest.h>

#include <cmath>

#include "datasets/worlds/building_export.h"
#include "datasets/worlds/occupancy_grid.h"
#include "datasets/worlds/routes.h"
#include "renderers/sensors/laser_scan.h"
#include "tests/datasets/worlds/world_test_util.h"

namespace perceptbench::worlds {
namespace {

bool NearOccupied(const OccupancyGrid& g, const Eigen::Vector2d& xy) {
  int ix = 0, iy = 0;
  if (!g.CellOf(xy, &ix, &iy)) return false;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = ix + dx, y = iy + dy;
      if (x >= 0 && y >= 0 && x < g.width && y < g.height && g.at(x, y) == OccupancyGrid::kOccupied) return true;
    }
  }
  return false;
}

TEST(LaserScanGridTest, BeamsEndOnOccupiedCellsAndCrossFreeOnes) {
  BuildingParams bp;
  bp.furnished = false;  // the walls-only grid is the whole scene
  bp.cross_wall_angle_deg = 80.0;
  const Building b = GenerateBuilding(bp, 21).value();
  const Mesh mesh = StructureMesh(b, false);
  const RayCaster scene = RayCaster::Build({{&mesh, Pose::Identity()}}, {1}).value();
  const OccupancyGrid g = MakeOccupancyGrid(b, 0);
  RouteParams rp;
  const Trajectory route = MakeRouteTrajectory(b, 0, RoomTour(b, 0), rp, 1).value();
  LaserScanParams lp;
  lp.range_noise_sigma_m = 0.0;
  int ends = 0, crossed = 0, grazing = 0;
  for (size_t k = 0; k < route.size(); k += 150) {
    // The laser 0.3 m above the floor (in the grid's height band), x forward, level.
    const Eigen::Vector3d forward = route[k].pose().linear().col(2);
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(std::atan2(forward.y(), forward.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(route[k].translation.x(), route[k].translation.y(), b.FloorZ(0) + 0.3);
    const LaserScan s = ScanLaser(scene, T, lp, 1).value();
    for (size_t i = 0; i < s.ranges.size(); i += 4) {
      ASSERT_TRUE(std::isfinite(s.ranges[i])) << "a closed building returns every beam";
      const Eigen::Vector2d dir = (T.linear() * Eigen::Vector3d(std::cos(s.AngleOf(i)), std::sin(s.AngleOf(i)), 0)).head<2>();
      const Eigen::Vector2d origin = T.translation().head<2>();
      bool via_stairwell = false;
      for (double r = 0; r < s.ranges[i]; r += 0.05) {
        const int room = b.RoomAt(0, origin + r * dir);
        via_stairwell = via_stairwell || (room >= 0 && b.rooms[room].type == RoomType::kStairwell);
      }
      if (via_stairwell) continue;  // the grid marks every step; a level beam passes over the lowest ones
      EXPECT_TRUE(NearOccupied(g, origin + (s.ranges[i] + 0.01) * dir)) << "pose " << k << " beam " << i;
      ++ends;
      // Before the hit the beam is in free space: never inside a wall piece, and on free cells except
      // where it grazes a wall closer than a cell (a cell is occupied when its centre is in a wall).
      for (double r = 0; r < s.ranges[i] - 0.1; r += 0.05) {
        int ix = 0, iy = 0;
        const Eigen::Vector2d p = origin + r * dir;
        ASSERT_TRUE(g.CellOf(p, &ix, &iy));
        ASSERT_FALSE(testing::InsideSolid(b, Eigen::Vector3d(p.x(), p.y(), T.translation().z())));
        if (g.at(ix, iy) != OccupancyGrid::kFree) {
          ASSERT_TRUE(NearOccupied(g, p)) << "pose " << k << " beam " << i << " r " << r;
          ++grazing;
        }
        ++crossed;
      }
    }
  }
  EXPECT_GT(ends, 1000);
  EXPECT_GT(crossed, 10000);
  EXPECT_LT(grazing, crossed / 200);  // under 0.5 %
}

}  // namespace
}  // namespace perceptbench::worlds
