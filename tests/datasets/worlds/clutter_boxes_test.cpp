// Off-axis clutter boxes (datasets/worlds/clutter_boxes.h): the silhouette share of a known box, boxes
// placed along a tour at set shares (share hit, yaw off the axes, clear of walls and furniture,
// seeded), and bad input.
#include "datasets/worlds/clutter_boxes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "datasets/worlds/routes.h"
#include "tests/datasets/worlds/world_test_util.h"

namespace perceptbench::worlds {
namespace {

using testing::DefaultBuilding;
using testing::InsideSolid;

// Every 25th pose (1 s apart) of floor 0's tour of the default (furnished) building, 40 of them.
std::vector<Pose> TourPoses() {
  RouteParams route;
  route.sensor_pitch_deg = 10.0;
  const Building& b = DefaultBuilding();
  const Trajectory t = MakeRouteTrajectory(b, 0, RoomTour(b, 0), route, 1).value();
  std::vector<Pose> out;
  for (size_t k = 0; k < t.size() && out.size() < 40; k += 25) out.push_back(t[k].pose());
  return out;
}

TEST(ClutterBoxesTest, SilhouetteOfAFrontoParallelSquareIsItsProjectedArea) {
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  Pose T_world_box = Pose::Identity();
  T_world_box.translation() = Eigen::Vector3d(0, 0, 2.0);
  // A 1 m x 0.5 m plate 1 mm thick at 2 m straight ahead: (525 / 2)^2 / 2 px of 640 x 480.
  const auto share = BoxSilhouetteShare(Eigen::Vector3d(1.0, 0.5, 0.001), T_world_box, Pose::Identity(), k);
  ASSERT_TRUE(share.has_value());
  EXPECT_NEAR(*share, 262.5 * 131.25 / (640.0 * 480.0), 2e-4);
  // Shifted right by 1.5 m, its left part stays in the image: clipped at u = 640.
  T_world_box.translation().x() = 1.5;
  const double left_edge_px = 525.0 * 1.0 / 2.0 + 320.0;  // x = 1.0 m at 2 m
  EXPECT_NEAR(*BoxSilhouetteShare(Eigen::Vector3d(1.0, 0.5, 0.001), T_world_box, Pose::Identity(), k),
              (640.0 - left_edge_px) * 131.25 / (640.0 * 480.0), 2e-4);
  // Behind the camera: no silhouette.
  T_world_box.translation() = Eigen::Vector3d(0, 0, -2.0);
  EXPECT_FALSE(BoxSilhouetteShare(Eigen::Vector3d::Ones(), T_world_box, Pose::Identity(), k).has_value());
}

TEST(ClutterBoxesTest, BoxesAlongATourHitTheShareOffAxisAndClearOfWalls) {
  const Building& b = DefaultBuilding();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(320, 240);
  const OffAxisBoxParams p;
  for (const double share : {0.1, 0.3, 0.5}) {
    int placed = 0;
    const std::vector<Pose> poses = TourPoses();
    for (size_t i = 0; i < poses.size(); ++i) {
      const auto box = PlaceOffAxisBox(b, 0, poses[i], k, share, p, 100 + i);
      ASSERT_TRUE(box.ok()) << box.status().message();
      if (!box->has_value()) continue;
      ++placed;
      const OffAxisBox& x = **box;
      EXPECT_NEAR(x.silhouette_share, share, p.share_tolerance);
      EXPECT_GE(std::abs(x.yaw_off_deg), p.yaw_off_min_deg);
      EXPECT_LE(std::abs(x.yaw_off_deg), p.yaw_off_max_deg);
      EXPECT_NEAR(x.T_world_box.translation().z(), x.side_m / 2, 1e-9) << "stands on floor 0";
      // Its corners and centre lie in no wall or stair piece.
      for (int c = 0; c < 9; ++c) {
        Eigen::Vector3d local = Eigen::Vector3d::Zero();
        if (c < 8) local = Eigen::Vector3d(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5) * (x.side_m * 0.999);
        EXPECT_FALSE(InsideSolid(b, x.T_world_box * local)) << "share " << share << " pose " << i;
      }
      const double yaw = std::atan2(x.T_world_box.linear()(1, 0), x.T_world_box.linear()(0, 0)) * 180.0 / M_PI;
      EXPECT_NEAR(yaw, x.yaw_off_deg, 1e-9);
      // The same seed, the same box.
      const auto again = PlaceOffAxisBox(b, 0, poses[i], k, share, p, 100 + i).value();
      ASSERT_TRUE(again.has_value());
      EXPECT_EQ(again->T_world_box.matrix(), x.T_world_box.matrix());
      EXPECT_EQ(again->side_m, x.side_m);
    }
    // Most views of the tour have room for a box; the corridors hold fewer of the large ones.
    EXPECT_GE(placed, share < 0.4 ? 30 : 15) << "share " << share;
  }
}

TEST(ClutterBoxesTest, BadInputIsNamed) {
  const Building& b = DefaultBuilding();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(80, 60);
  const Pose eye = TourPoses().front();
  OffAxisBoxParams p;
  auto share0 = PlaceOffAxisBox(b, 0, eye, k, 0.0, p, 1);
  ASSERT_FALSE(share0.ok());
  EXPECT_NE(share0.status().message().find("pixel_share"), std::string::npos);
  auto floor9 = PlaceOffAxisBox(b, 9, eye, k, 0.2, p, 1);
  ASSERT_FALSE(floor9.ok());
  EXPECT_NE(floor9.status().message().find("floor"), std::string::npos);
  p.yaw_off_max_deg = 5.0;  // below the minimum
  auto yaw = PlaceOffAxisBox(b, 0, eye, k, 0.2, p, 1);
  ASSERT_FALSE(yaw.ok());
  EXPECT_EQ(yaw.status().message().rfind("yaw_off_max_deg", 0), 0u) << yaw.status().message();
}

}  // namespace
}  // namespace perceptbench::worlds
