// Stable resting poses of a rigid model on a horizontal support plane (quasi-static, no dynamics):
// the candidate faces are the facets of the model's convex hull (PCL / qhull), coplanar hull
// triangles merged; a face is stable when the centre of mass projects inside it. Each stable pose
// carries its area and its quasi-static probability; scenes draw poses by one of them.
//
// Frames: model frame as CadModel defines it; "support" frame z up, the support plane is z = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// How a scene draws one of the stable resting poses.
enum class RestingPoseWeighting {
  kFaceArea,     // proportional to the face's area
  kQuasiStatic,  // RestingPose::quasi_static_probability (Moll and Erdmann 2002)
};
inline std::vector<std::pair<RestingPoseWeighting, const char*>> EnumNames(RestingPoseWeighting) {
  return {{RestingPoseWeighting::kFaceArea, "face_area"}, {RestingPoseWeighting::kQuasiStatic, "quasi_static"}};
}

struct RestingPoseOptions {
  double coplanar_angle_deg = 1.0;      // hull triangles whose normals differ by less than this form one
                                        // face (merges qhull's split facets and near-flat bottoms); not
                                        // from a paper
  double min_stability_margin_m = 0.0;  // a face is kept when the centre of mass projects at least this far
                                        // inside the face boundary (metres; 0 = anywhere inside)
  RestingPoseWeighting weighting = RestingPoseWeighting::kFaceArea;  // how scenes draw a pose
  Status Validate() const;
  // The one field list of the params codec (datasets/core/params_codec.h): JSON keys = member names.
  template <class F>
  void VisitFields(F&& f) {
    f("coplanar_angle_deg", coplanar_angle_deg);
    f("min_stability_margin_m", min_stability_margin_m);
    f("weighting", weighting);
  }
};

/// One way to rest: rotating the model by R_support_obj puts the face down (its outward normal to -z).
/// Any yaw about z may follow. The model then touches the plane with the face.
struct RestingPose {
  Eigen::Matrix3d R_support_obj = Eigen::Matrix3d::Identity();
  Eigen::Vector3d face_normal_obj = -Eigen::Vector3d::UnitZ();  // outward unit normal, model frame
  double face_area_m2 = 0.0;
  double stability_margin_m = 0.0;  // distance from the COM's projection to the face boundary (> 0 inside)
  double com_height_m = 0.0;        // height of the centre of mass above the plane when resting
  /// Quasi-static probability of coming to rest on this face when dropped in a uniformly random
  /// orientation (Moll and Erdmann, "Manipulation of pose distributions", IJRR 2002; Wiegley et al.
  /// 1996): the solid angle that the hull face subtends at the centre of mass, over 4 pi, plus the
  /// solid angles of the unstable faces that roll onto it (an unstable face tips over the boundary edge
  /// its centre-of-mass projection lies beyond, onto the hull face across that edge, until a stable
  /// face is reached). Sums to 1 over the stable poses (up to the faces merged below the coplanar
  /// angle). For a box with its centre of mass at the centre every face is stable and the probability
  /// is the face's own solid angle over 4 pi.
  double quasi_static_probability = 0.0;
};

/// The weight of `pose` for a scene draw under `weighting`.
double RestingPoseWeight(const RestingPose& pose, RestingPoseWeighting weighting);

/// All stable resting poses, sorted by face area (largest first). Errors name the model id: empty or
/// invalid mesh, degenerate (flat or collinear) hull, or no stable face (COM outside the hull).
Result<std::vector<RestingPose>> ComputeStableRestingPoses(const CadModel& model,
                                                           const RestingPoseOptions& options = {});

}  // namespace perceptbench
