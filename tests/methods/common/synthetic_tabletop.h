// Organized table-top clouds ray-cast for the segmentation tests: a 1.2 m square table (world z = 0)
// with axis-aligned boxes standing on it, seen by a pinhole camera (320 x 240, f = 300 px) from
// (0, -0.7, 0.7) m looking at the world origin. Noise-free; pixels that miss everything are NaN. Each
// pixel also records what it hit (-1: nothing, 0: the table, k + 1: box k), the test's ground truth.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

namespace perceptbench::testing_tabletop {

struct Box {
  Eigen::Vector3d min, max;  // world frame, metres
};

struct TabletopCloud {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;  // organized, camera frame (x right, y down, z forward)
  std::vector<int> hit;                     // per pixel: -1 nothing, 0 table, k + 1 box k
  /// The pixel indices that hit box k.
  std::vector<int> BoxPixels(int k) const {
    std::vector<int> out;
    for (size_t i = 0; i < hit.size(); ++i) {
      if (hit[i] == k + 1) out.push_back(static_cast<int>(i));
    }
    return out;
  }
};

/// Ray parameter of the nearest entry into `b` along origin + t dir (t > 0), or infinity (slab method).
inline double RayBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Box& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12) {
      if (origin[a] < b.min[a] || origin[a] > b.max[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (b.min[a] - origin[a]) / dir[a], tb = (b.max[a] - origin[a]) / dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0 > 0 ? t0 : std::numeric_limits<double>::infinity();
}

inline TabletopCloud CastTabletop(const std::vector<Box>& boxes) {
  const int w = 320, h = 240;
  const double f = 300, cx = 159.5, cy = 119.5, half_table = 0.6;
  const Eigen::Vector3d centre(0, -0.7, 0.7);
  const Eigen::Vector3d forward = (Eigen::Vector3d::Zero() - centre).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d R_world_camera;
  R_world_camera << right, down, forward;
  TabletopCloud out;
  out.cloud.width = w;
  out.cloud.height = h;
  out.cloud.is_dense = false;
  out.cloud.resize(static_cast<size_t>(w) * h);
  out.hit.assign(out.cloud.size(), -1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d ray_camera((u - cx) / f, (v - cy) / f, 1.0);
      const Eigen::Vector3d dir = R_world_camera * ray_camera;
      double best = std::numeric_limits<double>::infinity();
      int what = -1;
      if (dir.z() < 0) {
        const double t = -centre.z() / dir.z();
        const Eigen::Vector3d p = centre + t * dir;
        if (std::abs(p.x()) <= half_table && std::abs(p.y()) <= half_table) {
          best = t;
          what = 0;
        }
      }
      for (size_t k = 0; k < boxes.size(); ++k) {
        const double t = RayBox(centre, dir, boxes[k]);
        if (t < best) {
          best = t;
          what = static_cast<int>(k) + 1;
        }
      }
      auto& q = out.cloud[static_cast<size_t>(v) * w + u];
      q.r = q.g = q.b = 128;
      if (what < 0) {
        q.x = q.y = q.z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const Eigen::Vector3d p_camera = best * ray_camera;  // R^T (centre + t dir - centre) = t ray_camera
      q.x = static_cast<float>(p_camera.x());
      q.y = static_cast<float>(p_camera.y());
      q.z = static_cast<float>(p_camera.z());
      out.hit[static_cast<size_t>(v) * w + u] = what;
    }
  }
  return out;
}

/// Two 10 cm cubes 10 cm apart on the table.
inline TabletopCloud TwoSeparatedBoxes() {
  return CastTabletop({{{-0.15, -0.05, 0.0}, {-0.05, 0.05, 0.1}}, {{0.05, -0.05, 0.0}, {0.15, 0.05, 0.1}}});
}

/// A 10 x 10 x 8 cm box in front of a wider, taller one (20 x 10 x 16 cm) that it touches: seen from
/// the camera, the front box's top face meets the back box's front face in a concave 90-degree edge.
inline TabletopCloud TwoTouchingBoxes() {
  return CastTabletop({{{-0.05, -0.10, 0.0}, {0.05, 0.0, 0.08}}, {{-0.10, 0.0, 0.0}, {0.10, 0.10, 0.16}}});
}

/// |a ∩ b| / |a ∪ b| of two ascending index lists.
inline double IndexIou(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  const double uni = static_cast<double>(a.size() + b.size() - common.size());
  return uni > 0 ? common.size() / uni : 0.0;
}

/// The best IoU of `object` with any of `clusters`.
inline double BestIou(const std::vector<int>& object, const std::vector<std::vector<int>>& clusters) {
  double best = 0;
  for (const auto& c : clusters) best = std::max(best, IndexIou(object, c));
  return best;
}

}  // namespace perceptbench::testing_tabletop
