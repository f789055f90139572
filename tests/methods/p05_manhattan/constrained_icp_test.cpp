#include "methods/p05_manhattan/constrained_icp.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "methods/p05_manhattan/label_map.h"
#include "tests/methods/conformance/manhattan_conformance_data.h"
#include "tests/methods/conformance/sequence_conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench::p05 {
namespace {

constexpr double kIcpRad = test_support::kPi / 180.0;

// The room's exact points and labels seen from T_world_camera at `k`, in the camera frame.
LabeledPoints RoomView(const Pose& T_world_camera, const CameraIntrinsics& k) {
  const OrientedGrid grid = testing::AnalyticRoomGrid(testing::ConformanceRoom(), k, T_world_camera);
  return LabeledPointsOf(grid, testing::TrueLabels(grid, testing::TrueRCamWorld(T_world_camera)), false);
}

LabeledPoints ToWorld(const LabeledPoints& view, const Pose& T_world_camera) {
  LabeledPoints world = view;
  for (auto& p : world.points) p = (T_world_camera * p.cast<double>()).cast<float>();
  return world;
}

Pose Start() { return testing::BasePose(Eigen::Vector3d(1.6, 1.3, 0.5)) * testing::BaseToCamera(); }

// The map: the room seen from the start, wide-angle (world = map frame); the frame: seen at 160 x 120
// from a pose 4 cm, 3 cm, 2 cm and 1 degree (0.8 about the camera's y, 0.6 about its x) away. The
// rotation offset is the paper's operating point: the frame arrives de-rotated by its Manhattan
// estimate, "usually within 1 degree" (Sec. IV), so ICP mostly corrects translation. From the start,
// the ICP lands within 1 cm and 0.2 degrees of the true pose.
TEST(P05ConstrainedIcp, ConstrainedIcpRecoversKnownOffset) {
  const Pose T0 = Start();
  Pose offset = Pose::Identity();
  offset.linear() = (Eigen::AngleAxisd(0.8 * kIcpRad, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(0.6 * kIcpRad, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  offset.translation() = Eigen::Vector3d(0.04, -0.03, 0.02);
  const Pose T1 = T0 * offset;
  // The map covers more than the frame sees (a 102 x 86 degree view): a frame point beyond the map's
  // edge would pair with the edge and pull the frame back towards T0.
  CameraIntrinsics wide = CameraIntrinsics::KinectV1(800, 600);
  wide.fx = wide.fy = 320.0;
  const LabeledPoints map_points = ToWorld(RoomView(T0, wide), T0);
  const LabeledIndex map(map_points);
  EXPECT_GT(map.size(ManhattanLabel::kX), 1000u);
  EXPECT_GT(map.size(ManhattanLabel::kZ), 1000u);
  const LabeledPoints frame = RoomView(T1, CameraIntrinsics::KinectV1(160, 120));
  const ConstrainedIcpResult r = ConstrainedIcp(map, frame, T0, ConstrainedIcpParams());
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_LE(r.iterations, 20);
  const Pose error = T1.inverse() * r.T_map_camera;
  EXPECT_LT(error.translation().norm(), 0.01) << "iterations " << r.iterations << " converged " << r.converged;
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle() / kIcpRad, 0.2) << "iterations " << r.iterations;
  EXPECT_LT(r.rms_m, 0.01);
  // The frame thinned to per-label centroids of 2.5 cm cells: the centroids of planar cells lie on the
  // planes, so the same accuracy.
  ConstrainedIcpParams thin;
  thin.frame_cell_m = 0.025;
  const ConstrainedIcpResult t = ConstrainedIcp(map, frame, T0, thin);
  ASSERT_TRUE(t.status.ok()) << t.status.message();
  const Pose thin_error = T1.inverse() * t.T_map_camera;
  EXPECT_LT(thin_error.translation().norm(), 0.01);
  EXPECT_LT(Eigen::AngleAxisd(thin_error.linear()).angle() / kIcpRad, 0.2);
}

TEST(P05ConstrainedIcp, ThinToCellsKeepsOneCentroidPerCellAndLabel) {
  LabeledPoints points;
  points.points = {{0.001f, 0.001f, 0.001f}, {0.003f, 0.001f, 0.001f}, {0.002f, 0.002f, 0.002f}, {0.03f, 0.0f, 0.0f}};
  points.labels = {ManhattanLabel::kX, ManhattanLabel::kX, ManhattanLabel::kZ, ManhattanLabel::kX};
  const LabeledPoints thin = ThinToCells(points, 0.025);
  ASSERT_EQ(thin.size(), 3u);
  EXPECT_EQ(thin.labels, (std::vector<ManhattanLabel>{ManhattanLabel::kX, ManhattanLabel::kZ, ManhattanLabel::kX}));
  EXPECT_TRUE(thin.points[0].isApprox(Eigen::Vector3f(0.002f, 0.001f, 0.001f)));
  EXPECT_TRUE(thin.points[2].isApprox(Eigen::Vector3f(0.03f, 0.0f, 0.0f)));
}

TEST(P05ConstrainedIcp, PairsOnlySameLabelPointsAndFailsWithoutThem) {
  // A map of Z points only: a frame of X points finds no partner, whatever the distance.
  LabeledPoints map_points;
  LabeledPoints frame;
  for (int i = 0; i < 100; ++i) {
    map_points.points.emplace_back(0.01f * i, 0.0f, 0.0f);
    map_points.labels.push_back(ManhattanLabel::kZ);
    frame.points.emplace_back(0.01f * i, 0.0f, 0.0f);
    frame.labels.push_back(ManhattanLabel::kX);
  }
  const LabeledIndex map(map_points);
  EXPECT_EQ(map.size(ManhattanLabel::kX), 0u);
  const ConstrainedIcpResult r = ConstrainedIcp(map, frame, Pose::Identity(), ConstrainedIcpParams());
  EXPECT_FALSE(r.status.ok());
  EXPECT_EQ(r.correspondences, 0);
  EXPECT_TRUE(r.T_map_camera.isApprox(Pose::Identity())) << "the start comes back";
}

TEST(P05LabelOctreeMap, KeepsOneCellPerOccupiedVoxelAndLabel) {
  LabelOctreeMap map(0.025);
  LabeledPoints frame;
  // 100 points in one 2.5 cm cell labelled Z, 3 spread 10 cm apart labelled X.
  for (int i = 0; i < 100; ++i) {
    frame.points.emplace_back(0.0101f + 0.0001f * (i % 10), 0.0101f, 0.0101f);
    frame.labels.push_back(ManhattanLabel::kZ);
  }
  for (int i = 0; i < 3; ++i) {
    frame.points.emplace_back(0.1f * i + 0.01f, 0.51f, 0.01f);
    frame.labels.push_back(ManhattanLabel::kX);
  }
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  map.Insert(frame, T);
  EXPECT_EQ(map.Cells(ManhattanLabel::kZ), 1u);
  EXPECT_EQ(map.Cells(ManhattanLabel::kX), 3u);
  EXPECT_EQ(map.Cells(ManhattanLabel::kY), 0u);
  const LabeledPoints cells = map.OccupiedCells();
  ASSERT_EQ(cells.size(), 4u);
  for (size_t i = 0; i < cells.size(); ++i) {
    if (cells.labels[i] != ManhattanLabel::kZ) continue;
    EXPECT_NEAR(cells.points[i].x(), 1.0125, 1e-6) << "the cell centre, in the map frame";
    EXPECT_NEAR(cells.points[i].y(), 0.0125, 1e-6);
  }
  map.Insert(frame, T);
  EXPECT_EQ(map.Cells(ManhattanLabel::kX), 3u) << "the same cells again";
}

}  // namespace
}  // namespace perceptbench::p05
