#include "datasets/worlds/dominant_frame.h"

#include <cmath>

#include "datasets/core/check.h"

namespace perceptbench::worlds {

std::vector<Eigen::Vector2d> WallDirections(const Building& b) {
  return {Eigen::Vector2d::UnitY(), Eigen::Vector2d(1.0, -b.shear).normalized()};
}

ViewDominantFrame DominantFrameOfView(const Building& b, const Eigen::Matrix3d& R_world_camera,
                                      const NormalImage& normals, double tolerance_deg) {
  PB_CHECK(normals.channels == 3 && tolerance_deg > 0 && tolerance_deg < 45);
  const std::vector<Eigen::Vector2d> directions = WallDirections(b);
  const double cos_tol = std::cos(tolerance_deg * 3.14159265358979323846 / 180.0);
  ViewDominantFrame out;
  out.direction_pixels.assign(directions.size(), 0);
  for (size_t i = 0; i + 2 < normals.data.size(); i += 3) {
    const Eigen::Vector3d n_cam(normals.data[i], normals.data[i + 1], normals.data[i + 2]);
    const double norm = n_cam.norm();
    if (norm < 0.5) continue;  // no return
    const Eigen::Vector3d n = R_world_camera * (n_cam / norm);
    if (std::abs(n.z()) >= cos_tol) {
      ++out.up_pixels;
      continue;
    }
    for (size_t d = 0; d < directions.size(); ++d) {
      if (std::abs(n.x() * directions[d].x() + n.y() * directions[d].y()) >= cos_tol) ++out.direction_pixels[d];
    }
  }
  size_t best = 0;
  for (size_t d = 1; d < directions.size(); ++d) {
    if (out.direction_pixels[d] > out.direction_pixels[best]) best = d;
  }
  if (out.direction_pixels[best] > 0) out.direction = int(best);
  const Eigen::Vector3d x(directions[best].x(), directions[best].y(), 0.0), z = Eigen::Vector3d::UnitZ();
  out.R_world_frame.col(0) = x;
  out.R_world_frame.col(1) = z.cross(x);
  out.R_world_frame.col(2) = z;
  return out;
}

}  // namespace perceptbench::worlds
