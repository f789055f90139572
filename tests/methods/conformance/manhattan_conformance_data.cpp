#include "tests/methods/conformance/manhattan_conformance_data.h"

#include <cmath>
#include <limits>

namespace perceptbench::testing {
namespace {

// World axis (0, 1, 2) of the face of the room or of a box that `p` lies on, -1 if none.
int FaceAxis(const BoxRoom& world, const Eigen::Vector3d& p) {
  auto on_box = [&](const Eigen::AlignedBox3d& box) {
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(p[axis] - box.min()[axis]) < 1e-6 || std::abs(p[axis] - box.max()[axis]) < 1e-6) return axis;
    }
    return -1;
  };
  const int room_axis = on_box(world.room);
  if (room_axis >= 0) return room_axis;
  for (const auto& box : world.boxes) {
    const int axis = on_box(box);
    if (axis >= 0) return axis;
  }
  return -1;
}

}  // namespace

OrientedGrid AnalyticRoomGrid(const BoxRoom& world, const CameraIntrinsics& k, const Pose& T_world_camera) {
  const DepthImage depth = RoomDepth(world, k, T_world_camera);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  OrientedGrid grid;
  grid.width = k.width;
  grid.height = k.height;
  grid.points.assign(grid.size(), Eigen::Vector3f(nan, nan, nan));
  grid.normals = grid.points;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double z = depth.at(u, v);
      if (!(z > 0)) continue;
      const Eigen::Vector3d p = z * k.Unproject(u, v, 1.0);
      const int axis = FaceAxis(world, T_world_camera * p);
      if (axis < 0) continue;
      Eigen::Vector3d n = T_world_camera.linear().transpose().col(axis);
      if (n.dot(p) > 0) n = -n;
      const size_t i = size_t(v) * k.width + u;
      grid.points[i] = p.cast<float>();
      grid.normals[i] = n.cast<float>();
    }
  }
  return grid;
}

Eigen::Matrix3d TrueRCamWorld(const Pose& T_world_camera) { return T_world_camera.linear().transpose(); }

std::vector<ManhattanLabel> TrueLabels(const OrientedGrid& exact, const Eigen::Matrix3d& R_cam_world) {
  std::vector<ManhattanLabel> labels(exact.size(), ManhattanLabel::kNone);
  for (size_t i = 0; i < exact.size(); ++i) {
    if (!exact.normals[i].allFinite()) continue;
    Eigen::Index k = 0;
    if ((R_cam_world.transpose() * exact.normals[i].cast<double>()).cwiseAbs().maxCoeff(&k) > 0.999) {
      labels[i] = static_cast<ManhattanLabel>(1 + k);
    }
  }
  return labels;
}

}  // namespace perceptbench::testing
