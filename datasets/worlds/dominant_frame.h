// The dominant Manhattan frame one view of a building shows (issue 21, p05: "a dominant frame per
// frame (quasi rooms: floor + the wall with most pixels)"). In a Manhattan building every wall is
// along world x or y, so every view's frame is the world's (up to the 24 cube symmetries). In a
// quasi-Manhattan one (BuildingParams::cross_wall_angle_deg != 90) the corridor walls face world y
// and the cross walls another horizontal direction; a view's frame is then the floor's normal (world
// z) with the wall direction that covers most of the view's pixels, as the paper's two-axis minimal
// system ("the ground and a random wall", Sec. V) and its dominant frame ("the largest one in the
// data", Sec. III-B) read together.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "datasets/core/image.h"
#include "datasets/worlds/building.h"

namespace perceptbench::worlds {

/// The building's wall directions as horizontal unit normals (world xy), one per direction up to
/// sign: first the corridor walls' (world y), then the cross walls' ((1, -shear) normalised; world x
/// in a Manhattan building).
std::vector<Eigen::Vector2d> WallDirections(const Building& b);

/// One view's dominant frame.
struct ViewDominantFrame {
  /// Columns: the frame's X (the chosen wall direction's normal), Y = Z x X and Z = world up, in
  /// world coordinates. Multiply R_camera_world by it for the frame's axes in the camera.
  Eigen::Matrix3d R_world_frame = Eigen::Matrix3d::Identity();
  int direction = -1;                   // index into WallDirections(b); -1: no wall pixel in view
  std::vector<int64_t> direction_pixels;  // per wall direction, the pixels whose normal is near it
  int64_t up_pixels = 0;                // pixels whose normal is near world up or down (floor, ceiling, table tops)
};

/// The dominant frame of a view from its exact normals (camera frame, 3 channels, zero where there
/// is no return; RenderOptions::normals or FrameTruth::normals) and the camera's rotation
/// R_world_camera: each pixel's normal in the world counts for the wall direction within
/// `tolerance_deg` of it (either sign) or for up; the direction with most pixels is X (ties: the
/// lower index). With no wall pixel the frame is the first direction's and `direction` is -1.
/// REQUIRES: normals has 3 channels, tolerance_deg in (0, 45).
ViewDominantFrame DominantFrameOfView(const Building& b, const Eigen::Matrix3d& R_world_camera,
                                      const NormalImage& normals, double tolerance_deg);

}  // namespace perceptbench::worlds
