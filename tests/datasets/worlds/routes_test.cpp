#include "datasets/worlds/routes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "datasets/core/rng.h"
#include "datasets/worlds/occupancy_grid.h"
#include "datasets/worlds/path_planner.h"
#include "tests/datasets/worlds/world_test_util.h"
#include "tests/support/test_support.h"

namespace perceptbench::worlds {
namespace {

using testing::DefaultBuilding;
using testing::ShearedBuilding;

using test_support::kPi;

TEST(RoutesTest, TourKeepsClearOfWallsAndFurnitureAndVisitsEveryRoom) {
  for (const Building* b : {&DefaultBuilding(), &ShearedBuilding()}) {
    const RouteParams p;
    const std::vector<int> rooms = RoomTour(*b, 0);
    const Result<Trajectory> t = MakeRouteTrajectory(*b, 0, rooms, p, 1);
    ASSERT_TRUE(t.ok()) << t.status().message();
    OccupancyGridOptions o;
    o.include_furniture = true;
    const OccupancyGrid g = MakeOccupancyGrid(*b, 0, o);
    const std::vector<float> clear = ClearanceMap(g);
    std::set<int> visited;
    double min_clear = 1e9;
    for (const StampedPose& s : *t) {
      int ix = 0, iy = 0;
      ASSERT_TRUE(g.CellOf(s.translation.head<2>(), &ix, &iy));
      min_clear = std::min<double>(min_clear, clear[iy * g.width + ix]);
      visited.insert(b->RoomAt(0, s.translation.head<2>()));
    }
    // Smoothing rounds corners inside the planned clearance; it never reaches a wall.
    EXPECT_GT(min_clear, 0.2);
    for (int r : rooms) EXPECT_TRUE(visited.count(r)) << b->rooms[r].name;
  }
}

TEST(RoutesTest, SpeedRateHeightAndPitchAreAsAsked) {
  RouteParams p;
  p.speed_mps = 0.5;
  p.sensor_rate_hz = 10.0;
  p.sensor_height_m = 1.2;
  p.sensor_pitch_deg = 15.0;
  const Building& b = DefaultBuilding();
  const Trajectory t = MakeRouteTrajectory(b, 1, RoomTour(b, 1), p, 1).value();
  ASSERT_GT(t.size(), 100u);
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(t[k].timestamp_s, k * 0.1, 1e-12);
    EXPECT_NEAR(t[k].translation.z(), b.FloorZ(1) + 1.2, 1e-12);
    const Eigen::Vector3d forward = t[k].pose().linear().col(2);
    EXPECT_NEAR(std::asin(-forward.z()) * 180 / kPi, 15.0, 1e-9);
    const Eigen::Vector3d right = t[k].pose().linear().col(0);
    EXPECT_NEAR(right.z(), 0.0, 1e-12);  // no roll
    // The path is walked at 0.5 m/s: a step is at most 5 cm (shorter where it curves).
    if (k > 0) {
      EXPECT_LE((t[k].translation - t[k - 1].translation).norm(), 0.05 + 1e-9);
    }
  }
  double length = 0;
  for (size_t k = 1; k < t.size(); ++k) length += (t[k].translation - t[k - 1].translation).norm();
  EXPECT_GT(length / (t.back().timestamp_s - t.front().timestamp_s), 0.45);
}

TEST(RoutesTest, LoopsRevisitTheSamePlaces) {
  RouteParams p;
  p.loop = true;
  p.laps = 2;
  const Building& b = DefaultBuilding();
  const std::vector<int> rooms = {RoomTour(b, 0)[0], RoomTour(b, 0)[2], RoomTour(b, 0)[5]};
  const Trajectory t = MakeRouteTrajectory(b, 0, rooms, p, 1).value();
  EXPECT_LT((t.front().translation - t.back().translation).norm(), 0.05);
  // The laps are one closed path walked twice: every pose of the first lap has a pose of the second
  // within half a step.
  const size_t half = t.size() / 2;
  for (size_t i = 0; i < half; i += 10) {
    double best = 1e9;
    for (size_t j = half; j < t.size(); ++j) best = std::min(best, (t[i].translation - t[j].translation).norm());
    EXPECT_LT(best, 0.011) << i;  // half a step at 0.4 m/s and 30 Hz, plus float noise
  }
}

TEST(RoutesTest, HandHeldAddsBoundedSixDofMotionAndIsSeeded) {
  const Building& b = DefaultBuilding();
  const std::vector<int> rooms = RoomTour(b, 0);
  RouteParams p;
  const Trajectory base = MakeRouteTrajectory(b, 0, rooms, p, 5).value();
  p.hand_held = true;
  const Trajectory held = MakeRouteTrajectory(b, 0, rooms, p, 5).value();
  const Trajectory again = MakeRouteTrajectory(b, 0, rooms, p, 5).value();
  const Trajectory other = MakeRouteTrajectory(b, 0, rooms, p, 6).value();
  ASSERT_EQ(base.size(), held.size());
  double max_t = 0, max_r = 0, max_roll = 0;
  for (size_t k = 0; k < base.size(); ++k) {
    max_t = std::max(max_t, (held[k].translation - base[k].translation).cwiseAbs().maxCoeff());
    max_r = std::max(max_r, held[k].rotation.angularDistance(base[k].rotation));
    max_roll = std::max(max_roll, std::abs(held[k].pose().linear().col(0).z()));
  }
  EXPECT_LE(max_t, p.sway_translation_m + p.shake_translation_m + 1e-12);
  EXPECT_GT(max_t, 0.5 * p.sway_translation_m);
  EXPECT_GT(max_roll, 0.05);  // rolls, which the robot never does
  EXPECT_LT(max_r, std::sqrt(3.0) * (p.sway_rotation_deg + p.shake_rotation_deg) * kPi / 180);
  EXPECT_EQ(held.back().rotation.coeffs(), again.back().rotation.coeffs());
  EXPECT_NE(held.back().rotation.coeffs(), other.back().rotation.coeffs());
}

TEST(RoutesTest, BadRoutesAreErrors) {
  const Building& b = DefaultBuilding();
  RouteParams p;
  p.laps = 2;
  EXPECT_EQ(MakeRouteTrajectory(b, 0, RoomTour(b, 0), p, 1).status().message().rfind("laps:", 0), 0u);
  p = RouteParams{};
  const Result<Trajectory> wrong_floor = MakeRouteTrajectory(b, 0, {RoomTour(b, 0)[0], RoomTour(b, 1)[0]}, p, 1);
  ASSERT_FALSE(wrong_floor.ok());
  EXPECT_NE(wrong_floor.status().message().find("is not on floor 0"), std::string::npos);
  p.clearance_m = 0.5;  // more than half a door's width
  const Result<Trajectory> blocked = MakeRouteTrajectory(b, 0, RoomTour(b, 0), p, 1);
  ASSERT_FALSE(blocked.ok());
  EXPECT_EQ(blocked.status().message().rfind("route: f0_corridor_0 to the next room: no path keeps the clearance", 0), 0u) << blocked.status().message();
}

}  // namespace
}  // namespace perceptbench::worlds
