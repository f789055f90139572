#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "datasets/worlds/occupancy_grid.h"
#include "datasets/worlds/path_planner.h"
#include "datasets/worlds/routes.h"
#include "tests/datasets/worlds/world_test_util.h"
#include "tests/support/test_support.h"

namespace perceptbench::worlds {
namespace {

using testing::DefaultBuilding;
using testing::InsideSolid;
using test_support::kPi;

double Yaw(const StampedPose& s) {
  const Eigen::Vector3d f = s.pose().linear().col(2);
  return std::atan2(f.y(), f.x());
}

// Lap 0 pose nearest to `p` among `route`'s lap-0 poses: its index.
size_t NearestFirstLap(const Route& route, const Eigen::Vector3d& p) {
  size_t best = 0;
  double d_best = 1e18;
  for (size_t j = 0; j < route.trajectory.size() && route.lap[j] == 0; ++j) {
    const double d = (route.trajectory[j].translation - p).norm();
    if (d < d_best) d_best = d, best = j;
  }
  return best;
}

TEST(RouteRevisitsTest, RevisitsPassWithinTheOffsetOfTheFirstLap) {
  const Building& b = DefaultBuilding();
  RouteParams p;
  p.loop = true;
  p.laps = 3;
  p.lap_lateral_offset_m = 0.2;
  p.lap_heading_offset_deg = 15.0;
  p.lap_lighting.resize(3);
  p.lap_lighting[1].intensity = 0.5;
  p.lap_lighting[2].colour = {1.0, 0.8, 0.6};
  const std::vector<int> rooms = {RoomTour(b, 0)[0], RoomTour(b, 0)[2], RoomTour(b, 0)[5]};
  const Route r = MakeRoute(b, rooms, p, 1).value();
  ASSERT_EQ(r.lap.size(), r.trajectory.size());
  ASSERT_EQ(r.lighting.size(), r.trajectory.size());
  OccupancyGridOptions o;
  o.include_furniture = true;
  const OccupancyGrid g = MakeOccupancyGrid(b, 0, o);
  const std::vector<float> clear = ClearanceMap(g);
  for (int lap = 1; lap < 3; ++lap) {
    std::vector<double> dist, turn;
    const double lap_start = [&] {
      for (size_t k = 0; k < r.lap.size(); ++k) if (r.lap[k] == lap) return r.trajectory[k].timestamp_s;
      return 0.0;
    }();
    for (size_t k = 0; k < r.trajectory.size(); ++k) {
      if (r.lap[k] != lap) continue;
      EXPECT_EQ(r.lighting[k].intensity, p.lap_lighting[lap].intensity);
      EXPECT_EQ(r.lighting[k].colour, p.lap_lighting[lap].colour);
      const size_t j = NearestFirstLap(r, r.trajectory[k].translation);
      dist.push_back((r.trajectory[k].translation - r.trajectory[j].translation).norm());
      if (r.trajectory[k].timestamp_s > lap_start + 3.0) {  // the camera has turned to its lap's heading
        turn.push_back(std::remainder(Yaw(r.trajectory[k]) - Yaw(r.trajectory[j]), 2 * kPi) * 180 / kPi);
      }
      int ix = 0, iy = 0;
      ASSERT_TRUE(g.CellOf(r.trajectory[k].translation.head<2>(), &ix, &iy));
      EXPECT_GT(clear[iy * g.width + ix], 0.2) << "lap " << lap << " t " << r.trajectory[k].timestamp_s;
    }
    ASSERT_FALSE(dist.empty());
    std::sort(dist.begin(), dist.end());
    std::sort(turn.begin(), turn.end());
    // Every revisit passes within its lap's offset (plus half a pose step) of a first-lap pose; lap 1
    // runs at its offset most of the way (lap 2's doubled offset is capped by the rooms' clearance more often).
    EXPECT_LE(dist.back(), lap * p.lap_lateral_offset_m + 0.011) << lap;
    if (lap == 1) EXPECT_GT(dist[dist.size() / 2], 0.8 * p.lap_lateral_offset_m);
    EXPECT_GT(dist[dist.size() / 2], 0.5 * p.lap_lateral_offset_m) << lap;
    EXPECT_NEAR(turn[turn.size() / 2], lap * p.lap_heading_offset_deg, 3.0) << lap;
  }
  for (size_t k = 0; k < r.trajectory.size() && r.lap[k] == 0; ++k) EXPECT_EQ(r.lighting[k].intensity, 1.0);
}

TEST(RouteRevisitsTest, LapLightingMustMatchTheLaps) {
  RouteParams p;
  p.loop = true;
  p.laps = 2;
  p.lap_lighting.resize(3);
  EXPECT_EQ(p.Validate().message().rfind("lap_lighting:", 0), 0u) << p.Validate().message();
  p.lap_lighting.resize(2);
  p.lap_lighting[1].intensity = -1.0;
  EXPECT_EQ(p.Validate().message().rfind("lap_lighting[1].", 0), 0u) << p.Validate().message();
}

TEST(RouteRevisitsTest, TwoFloorRouteClimbsTheStairAndStaysClear) {
  const Building& b = DefaultBuilding();
  RouteParams p;
  const std::vector<int> rooms = {RoomTour(b, 0)[1], RoomTour(b, 0)[0], RoomTour(b, 1)[0], RoomTour(b, 1)[2]};
  const Result<Route> route = MakeRoute(b, rooms, p, 1);
  ASSERT_TRUE(route.ok()) << route.status().message();
  const Route& r = *route;
  OccupancyGridOptions o;
  o.include_furniture = true;
  const OccupancyGrid grids[2] = {MakeOccupancyGrid(b, 0, o), MakeOccupancyGrid(b, 1, o)};
  const std::vector<float> clear[2] = {ClearanceMap(grids[0]), ClearanceMap(grids[1])};
  int on_floor[2] = {0, 0}, on_stair = 0;
  double previous_z = -1e9;
  for (size_t k = 0; k < r.trajectory.size(); ++k) {
    const Eigen::Vector3d eye = r.trajectory[k].translation;
    EXPECT_GE(eye.z(), previous_z - 1e-12) << k;  // climbs, never descends
    previous_z = eye.z();
    EXPECT_FALSE(InsideSolid(b, eye)) << k;
    const int f = r.floor[k];
    if (std::abs(eye.z() - (b.FloorZ(f) + p.sensor_height_m)) > 1e-9) {
      ++on_stair;
      EXPECT_EQ(b.rooms[b.RoomAt(0, eye.head<2>())].type, RoomType::kStairwell) << k;
      continue;
    }
    ++on_floor[f];
    int ix = 0, iy = 0;
    ASSERT_TRUE(grids[f].CellOf(eye.head<2>(), &ix, &iy));
    EXPECT_GT(clear[f][iy * grids[f].width + ix], 0.2) << "floor " << f << " t " << r.trajectory[k].timestamp_s;
  }
  EXPECT_GT(on_floor[0], 100);
  EXPECT_GT(on_floor[1], 100);
  // The flight: floor_height_m of rise over about (stairwell depth - landing) of run, at 0.4 m/s and 30 Hz.
  EXPECT_GT(on_stair, 150);
  EXPECT_NEAR(r.trajectory.front().translation.z(), b.FloorZ(0) + p.sensor_height_m, 1e-12);
  EXPECT_NEAR(r.trajectory.back().translation.z(), b.FloorZ(1) + p.sensor_height_m, 1e-12);
  EXPECT_EQ(r.floor.front(), 0);
  EXPECT_EQ(r.floor.back(), 1);
}

TEST(RouteRevisitsTest, LightingFileRoundTrips) {
  const Building& b = DefaultBuilding();
  RouteParams p;
  p.loop = true;
  p.laps = 2;
  p.lap_lighting.resize(2);
  p.lap_lighting[1].direction_cam = {-0.2, 0.7, 1.0 / 3.0};
  p.lap_lighting[1].ambient = 0.1;
  const Route r = MakeRoute(b, {RoomTour(b, 0)[0], RoomTour(b, 0)[1]}, p, 1).value();
  const std::string path = (test_support::FreshTempDir("route_lighting") / "lighting.txt").string();
  ASSERT_TRUE(WriteRouteLighting(r, path).ok());
  Route back;
  back.trajectory = r.trajectory;
  ASSERT_TRUE(ReadRouteLighting(path, &back).ok());
  EXPECT_EQ(back.lap, r.lap);
  EXPECT_EQ(back.floor, r.floor);
  for (size_t k = 0; k < r.lighting.size(); ++k) {
    EXPECT_EQ(back.lighting[k].direction_cam, r.lighting[k].direction_cam);
    EXPECT_EQ(back.lighting[k].ambient, r.lighting[k].ambient);
  }
  back.trajectory.pop_back();
  const Status short_trajectory = ReadRouteLighting(path, &back);
  EXPECT_NE(short_trajectory.message().find("lines for"), std::string::npos) << short_trajectory.message();
}

}  // namespace
}  // namespace perceptbench::worlds
