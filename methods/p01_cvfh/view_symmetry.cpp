// ViewsRelatedBySymmetry (view_symmetry.h).
#include "methods/p01_cvfh/view_symmetry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace perceptbench::p01 {
namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;

/// A camera reduced to what a roll-invariant descriptor sees: optical centre and viewing direction
/// (model frame).
struct Camera {
  Vector3d centre;
  Vector3d direction;
};

Camera Apply(const Matrix4d& G, const Camera& a) {
  const Matrix3d R = G.topLeftCorner<3, 3>();
  return {R * a.centre + G.topRightCorner<3, 1>(), (R * a.direction).normalized()};
}

double Angle(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

bool Close(const Camera& a, const Camera& b, const Vector3d& reference, double tol) {
  const double scale = std::max((b.centre - reference).norm(), 1e-9);
  return (a.centre - b.centre).norm() / scale <= tol && Angle(a.direction, b.direction) <= tol;
}

/// Is there a rotation about the line (axis, through o) taking a onto b?
bool CloseUnderAxis(const Camera& a, const Camera& b, const Vector3d& axis, const Vector3d& o, double tol) {
  const Vector3d pa = a.centre - o;
  const Vector3d pb = b.centre - o;
  Vector3d ra = pa - axis * axis.dot(pa);
  Vector3d rb = pb - axis * axis.dot(pb);
  const double scale = std::max(pb.norm(), 1e-9);
  if (ra.norm() / scale <= tol || rb.norm() / scale <= tol) {
    // Centres on the axis: the rotation angle is set by the viewing directions instead.
    ra = a.direction - axis * axis.dot(a.direction);
    rb = b.direction - axis * axis.dot(b.direction);
  }
  double theta = 0.0;
  if (ra.norm() > 1e-12 && rb.norm() > 1e-12) theta = std::atan2(axis.dot(ra.cross(rb)), ra.dot(rb));
  const Matrix3d R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
  return Close(Camera{o + R * pa, R * a.direction}, b, o, tol);
}

/// Is there any rotation about o taking a onto b? (Same distance from o, same angle between the
/// viewing direction and the line to o.)
bool CloseUnderAnyRotation(const Camera& a, const Camera& b, const Vector3d& o, double tol) {
  const Vector3d pa = a.centre - o;
  const Vector3d pb = b.centre - o;
  const double scale = std::max(pb.norm(), 1e-9);
  if (std::abs(pa.norm() - pb.norm()) / scale > tol) return false;
  if (pa.norm() < 1e-12 || pb.norm() < 1e-12) return true;
  return std::abs(Angle(a.direction, pa) - Angle(b.direction, pb)) <= tol;
}

}  // namespace

bool ViewsRelatedBySymmetry(const Pose& T_obj_cam_a, const Pose& T_obj_cam_b, const std::vector<Symmetry>& symmetries,
                            double tolerance_rad) {
  if (symmetries.empty()) return false;
  const Camera a{T_obj_cam_a.translation(), T_obj_cam_a.linear().col(2).normalized()};
  const Camera b{T_obj_cam_b.translation(), T_obj_cam_b.linear().col(2).normalized()};

  std::vector<Matrix4d> discrete{Matrix4d::Identity()};
  std::vector<const Symmetry*> continuous;
  for (const Symmetry& s : symmetries) {
    if (s.kind == Symmetry::Kind::kDiscrete) {
      discrete.push_back(s.transform);
    } else if (s.axis.norm() > 1e-12) {
      continuous.push_back(&s);
    }
  }
  const size_t generators = discrete.size();
  for (size_t i = 1; i < generators; ++i) {
    for (size_t j = 1; j < generators; ++j) discrete.push_back(discrete[i] * discrete[j]);
  }
  bool sphere = false;
  for (size_t i = 1; i < continuous.size() && !sphere; ++i) {
    sphere = continuous[i]->axis.normalized().cross(continuous[0]->axis.normalized()).norm() > 1e-6;
  }
  const Vector3d reference = continuous.empty() ? Vector3d::Zero() : continuous[0]->offset;
  for (const Matrix4d& G : discrete) {
    const Camera ga = Apply(G, a);
    bool related = false;
    if (sphere) {
      related = CloseUnderAnyRotation(ga, b, continuous[0]->offset, tolerance_rad);
    } else if (!continuous.empty()) {
      related = CloseUnderAxis(ga, b, continuous[0]->axis.normalized(), continuous[0]->offset, tolerance_rad);
    } else {
      related = Close(ga, b, reference, tolerance_rad);
    }
    if (related) return true;
  }
  return false;
}

}  // namespace perceptbench::p01
