// pcl_gicp_odometry on exact depth of the analytic box room (sequence_conformance_data.h).
#include "methods/baselines/gicp_odometry/gicp_odometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "methods/api/sequence_runs.h"
#include "tests/methods/conformance/sequence_conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

// Distance from `p` to the nearest surface of the room (walls from inside, boxes from outside).
double DistanceToRoomSurface(const testing::BoxRoom& world, const Eigen::Vector3d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    d = std::min({d, std::abs(p[a] - world.room.min()[a]), std::abs(p[a] - world.room.max()[a])});
  }
  for (const auto& box : world.boxes) {
    const Eigen::Vector3d outside = (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0);
    const double inside = -(box.min() - p).cwiseMax(p - box.max()).maxCoeff();
    d = std::min(d, outside.norm() > 0 ? outside.norm() : inside);
  }
  return d;
}

// Two 160 x 120 frames 6.7 cm and 2 degrees apart: GICP recovers the motion within 1 cm and 0.5
// degree (a fifth of the 5 cm voxel, whose centroids differ between the two views).
TEST(GicpOdometryTest, RecoversAKnownMotionBetweenTwoFrames) {
  const auto& room = testing::ConformanceRoom();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  const Eigen::Vector3d p0(2.0, 1.5, 0.3), p1(2.06, 1.53, 0.3 + 2.0 * test_support::kPi / 180.0);
  InMemoryFrameSource source = testing::RoomSequence("pair", room, {p0, p1}, k);
  GicpOdometry odometry{GicpOdometryParams()};
  const OdometryRun run = RunOdometry(odometry, source, {});
  ASSERT_TRUE(run.begin.ok());
  ASSERT_EQ(run.steps.size(), 2u);
  ASSERT_TRUE(run.steps[1].status.ok()) << run.steps[1].status.message();
  const Pose truth = source.GroundTruth()[0].pose().inverse() * source.GroundTruth()[1].pose();
  const Pose error = truth.inverse() * run.steps[1].T_world_camera;
  RecordProperty("translation_error_mm", std::to_string(1000.0 * error.translation().norm()));
  RecordProperty("rotation_error_deg", std::to_string(Eigen::AngleAxisd(error.linear()).angle() * 180.0 / test_support::kPi));
  EXPECT_LT(error.translation().norm(), 0.01) << "estimated " << run.steps[1].T_world_camera.translation().transpose()
                                              << " true " << truth.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle(), 0.5 * test_support::kPi / 180.0);
}

// The map of a short drive lies on the room's surfaces: every map point within a voxel's
// half-diagonal (4.3 cm) plus 1 cm, the median within 1 cm.
TEST(GicpOdometryTest, MapPointsLieOnTheRoomSurfaces) {
  const auto& room = testing::ConformanceRoom();
  InMemoryFrameSource source = testing::RoomSequence("drive", room, testing::ForwardPath(), CameraIntrinsics::KinectV1(160, 120));
  GicpOdometry odometry{GicpOdometryParams()};
  OdometrySetup setup;
  setup.T_world_first_camera = source.GroundTruth().front().pose();  // the map in the room's frame
  const OdometryRun run = RunOdometry(odometry, source, setup);
  ASSERT_TRUE(run.result.status.ok()) << run.result.status.message();
  ASSERT_GT(run.result.map.points.size(), 100u);
  EXPECT_EQ(run.result.map.colors.size(), run.result.map.points.size());
  std::vector<double> d;
  for (const Eigen::Vector3f& p : run.result.map.points) d.push_back(DistanceToRoomSurface(room, p.cast<double>()));
  std::sort(d.begin(), d.end());
  RecordProperty("map_points", std::to_string(d.size()));
  RecordProperty("max_distance_mm", std::to_string(1000.0 * d.back()));
  RecordProperty("median_distance_mm", std::to_string(1000.0 * d[d.size() / 2]));
  EXPECT_LT(d.back(), 0.053);
  EXPECT_LT(d[d.size() / 2], 0.01);
}

TEST(GicpOdometryTest, ParamsAreValidatedByName) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"voxel_leaf_m", 0.0}, {"max_depth_m", 0.1}, {"correspondence_randomness", 1}, {"initial_guess", "zero"}}) {
    const auto made = GicpOdometry::Create(nlohmann::json{{key, value}});
    ASSERT_FALSE(made.ok()) << key;
    EXPECT_EQ(made.status().message().rfind(key, 0), 0u) << made.status().message();
  }
}

}  // namespace
}  // namespace perceptbench
