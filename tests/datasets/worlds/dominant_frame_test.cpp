// The dominant frame of a view (datasets/worlds/dominant_frame.h) on real OSMesa renders of one
// unfurnished floor, exact depth and normals at 160 x 120: in a quasi-Manhattan building (cross walls
// 15 degrees off square) a view facing a cross wall takes the cross walls' frame and a view along the
// corridor walls the world's; in a Manhattan building every view's frame is the world's.
#include "datasets/worlds/dominant_frame.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderers/sequences/rendered_sequence.h"

namespace perceptbench::worlds {
namespace {

std::shared_ptr<const Building> FloorWithCrossWallsAt(double angle_deg) {
  BuildingParams p;
  p.num_floors = 1;
  p.cells_x = 3;
  p.cells_y = 3;
  p.furnished = false;
  p.cross_wall_angle_deg = angle_deg;
  return std::make_shared<const Building>(GenerateBuilding(p, 9).value());
}

// The room of floor 0 with the largest floor area (a view from its centre sees its walls).
const Room& LargestFloor0Room(const Building& b) {
  const Room* best = &b.rooms.front();
  for (const Room& r : b.rooms) {
    if (r.floor == 0 && r.uv.volume() > best->uv.volume()) best = &r;
  }
  return *best;
}

struct DominantTestView {
  Eigen::Matrix3d R_world_camera;
  FrameTruth truth;
};

// A camera at 1.2 m over the room's centre looking along the horizontal `direction`, pitched 10 degrees
// down (the tours' mount).
DominantTestView RenderDominantTestView(std::shared_ptr<const Building> b, const Eigen::Vector2d& direction) {
  const Room& room = LargestFloor0Room(*b);
  const Eigen::Vector3d eye(room.centre.x(), room.centre.y(), 1.2);
  const Eigen::Vector3d ahead(direction.x(), direction.y(), -std::tan(10.0 * 3.14159265358979323846 / 180.0));
  RenderedSequenceInput in;
  in.building = std::move(b);
  in.T_world_camera.push_back(StampedPose::FromPose(0.0, LookAt(eye, eye + ahead, Eigen::Vector3d::UnitZ())));
  in.mount = {1.2, 10.0};
  in.trial_id = "dominant_frame";
  RenderedSequenceParams params;
  params.intrinsics = CameraIntrinsics::KinectV1(160, 120);
  params.kinect_noise = false;
  params.truth_images = true;
  auto sequence = RenderedSequence::Create(in, params);
  EXPECT_TRUE(sequence.ok()) << sequence.status().message();
  auto truth = (*sequence)->Truth(0);
  EXPECT_TRUE(truth.ok()) << truth.status().message();
  return {in.T_world_camera[0].pose().linear(), *truth};
}

// |cos| of the angle between the frame's X and a horizontal direction.
double DominantXAlignment(const ViewDominantFrame& f, const Eigen::Vector2d& d) {
  return std::abs(f.R_world_frame.col(0).head<2>().dot(d));
}

TEST(DominantFrameTest, ShearedRoomViewTakesTheWallWithMostPixels) {
  const auto b = FloorWithCrossWallsAt(75.0);
  const std::vector<Eigen::Vector2d> dirs = WallDirections(*b);
  ASSERT_EQ(dirs.size(), 2u);
  // The cross walls' normal is 15 degrees off world x.
  EXPECT_NEAR(std::acos(dirs[1].x()) * 180.0 / 3.14159265358979323846, 15.0, 1e-9);

  const DominantTestView cross = RenderDominantTestView(b, dirs[1]);
  const ViewDominantFrame at_cross = DominantFrameOfView(*b, cross.R_world_camera, cross.truth.normals, 5.0);
  EXPECT_EQ(at_cross.direction, 1);
  EXPECT_GT(at_cross.direction_pixels[1], at_cross.direction_pixels[0]);
  EXPECT_GT(at_cross.up_pixels, 0);
  EXPECT_NEAR(DominantXAlignment(at_cross, dirs[1]), 1.0, 1e-12);
  // Off the world frame by the walls' 15 degrees about the vertical.
  EXPECT_NEAR(at_cross.R_world_frame.col(0).head<2>().dot(Eigen::Vector2d::UnitX()), std::cos(15.0 * 3.14159265358979323846 / 180.0), 1e-9);

  const DominantTestView corridor = RenderDominantTestView(b, dirs[0]);
  const ViewDominantFrame at_corridor = DominantFrameOfView(*b, corridor.R_world_camera, corridor.truth.normals, 5.0);
  EXPECT_EQ(at_corridor.direction, 0);
  EXPECT_GT(at_corridor.direction_pixels[0], at_corridor.direction_pixels[1]);
  EXPECT_NEAR(DominantXAlignment(at_corridor, Eigen::Vector2d::UnitY()), 1.0, 1e-12);
  // Every frame is proper and keeps world up as Z.
  for (const auto* f : {&at_cross, &at_corridor}) {
    EXPECT_NEAR(f->R_world_frame.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(f->R_world_frame.col(2).isApprox(Eigen::Vector3d::UnitZ()));
  }
}

TEST(DominantFrameTest, ManhattanViewsTakeTheWorldFrame) {
  const auto b = FloorWithCrossWallsAt(90.0);
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1).normalized()}) {
    const DominantTestView v = RenderDominantTestView(b, d);
    const ViewDominantFrame f = DominantFrameOfView(*b, v.R_world_camera, v.truth.normals, 5.0);
    ASSERT_GE(f.direction, 0);
    // X is world x or y: the world frame up to a cube symmetry.
    EXPECT_NEAR(std::max(DominantXAlignment(f, Eigen::Vector2d::UnitX()), DominantXAlignment(f, Eigen::Vector2d::UnitY())), 1.0, 1e-12);
  }
}

TEST(DominantFrameTest, ViewWithoutWallsHasNoDirection) {
  const auto b = FloorWithCrossWallsAt(75.0);
  NormalImage normals(4, 3, 3, 0.0f);
  for (size_t i = 2; i < normals.data.size(); i += 3) normals.data[i] = -1.0f;  // camera looking straight down
  // Camera z (forward) = world down: its normals -z face world up.
  Eigen::Matrix3d R_world_camera;
  R_world_camera << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const ViewDominantFrame f = DominantFrameOfView(*b, R_world_camera, normals, 5.0);
  EXPECT_EQ(f.direction, -1);
  EXPECT_EQ(f.up_pixels, 12);
}

}  // namespace
}  // namespace perceptbench::worlds
