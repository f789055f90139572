// Pinhole camera model. Camera frame (OpenCV convention): x right, y down, z forward, metres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace perceptbench {

/// Pinhole intrinsics in pixels. Pixel (u, v) centre is at integer coordinates (u = column).
struct CameraIntrinsics {
  int width = 640;    // pixels
  int height = 480;   // pixels
  double fx = 525.0;  // pixels, Kinect v1 default
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;

  // The one field list of the params codec (datasets/core/params_codec.h).
  template <class F>
  void VisitFields(F&& f) {
    f("width", width);
    f("height", height);
    f("fx", fx);
    f("fy", fy);
    f("cx", cx);
    f("cy", cy);
  }

  /// Kinect v1 defaults scaled to another resolution (keeps the 62.7 x 49.1 degree field of view).
  static CameraIntrinsics KinectV1(int width = 640, int height = 480) {
    CameraIntrinsics k;
    const double s = width / 640.0;
    k.width = width;
    k.height = height;
    k.fx = 525.0 * s;
    k.fy = 525.0 * s;
    k.cx = (width - 1) / 2.0;
    k.cy = (height - 1) / 2.0;
    return k;
  }

  /// Point in the camera frame at pixel (u, v) with depth z (metres along the optical axis).
  Eigen::Vector3d Unproject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
  /// Pixel of a camera-frame point (requires p.z() > 0).
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }
};

/// Rigid transform T_a_b maps points in frame b to frame a (p_a = T_a_b * p_b).
using Pose = Eigen::Isometry3d;

/// Camera pose looking from `eye` at `target` with `up` hint, as T_world_cam (camera z = viewing
/// direction, camera y = down). Requires eye != target and up not parallel to the viewing direction.
Pose LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);

}  // namespace perceptbench
