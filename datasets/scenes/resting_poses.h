// Stable resting poses of a rigid model on a horizontal support plane (quasi-static, no dynamics):
// the candidate faces are the facets of the model's convex hull (PCL / qhull), coplanar hull
// triangles merged; a face is stable when the centre of mass projects inside it.
//
// Frames: model frame as CadModel defines it; "support" frame z up, the support plane is z = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

struct RestingPoseOptions {
  double coplanar_angle_deg = 1.0;      // hull triangles whose normals differ by less than this form one
                                        // face (merges qhull's split facets and near-flat bottoms); not
                                        // from a paper
  double min_stability_margin_m = 0.0;  // a face is kept when the centre of mass projects at least this far
                                        // inside the face boundary (metres; 0 = anywhere inside)
  Status Validate() const;
  // The one field list of the params codec (datasets/core/params_codec.h): JSON keys = member names.
  template <class F>
  void VisitFields(F&& f) {
    f("coplanar_angle_deg", coplanar_angle_deg);
    f("min_stability_margin_m", min_stability_margin_m);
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
};

/// All stable resting poses, sorted by face area (largest first). Errors name the model id: empty or
/// invalid mesh, degenerate (flat or collinear) hull, or no stable face (COM outside the hull).
Result<std::vector<RestingPose>> ComputeStableRestingPoses(const CadModel& model,
                                                           const RestingPoseOptions& options = {});

}  // namespace perceptbench
