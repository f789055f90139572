#include "datasets/core/camera.h"

#include "datasets/core/check.h"

namespace perceptbench {

Pose LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  PB_CHECK(z.allFinite()) << "LookAt: eye equals target";
  // Camera y points down (-up), and x = y cross z = (-up) cross z = z cross up.
  Eigen::Vector3d x = z.cross(up);
  PB_CHECK(x.norm() > 1e-9) << "LookAt: up is parallel to the viewing direction";
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Pose T = Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

}  // namespace perceptbench
