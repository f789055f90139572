// Test data of the Manhattan-frame family: the analytic box room (sequence_conformance_data.h) as an
// oriented grid with exact points and exact face normals, and its true Manhattan rotation.
#pragma once

#include "datasets/core/camera.h"
#include "methods/api/manhattan_estimator.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench::testing {

/// Exact organized points (camera frame) and normals of the room's and boxes' faces seen from
/// T_world_camera at `k`, normals facing the camera; NaN where a ray hits nothing.
OrientedGrid AnalyticRoomGrid(const BoxRoom& world, const CameraIntrinsics& k, const Pose& T_world_camera);

/// R_cam_world of the room's frame (world X, Y, Z = the room's axes) seen from T_world_camera.
Eigen::Matrix3d TrueRCamWorld(const Pose& T_world_camera);

/// The label of every pixel from the exact normals and the true rotation (kNone where invalid).
std::vector<ManhattanLabel> TrueLabels(const OrientedGrid& exact, const Eigen::Matrix3d& R_cam_world);

}  // namespace perceptbench::testing
