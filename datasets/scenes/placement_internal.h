// Internal helpers shared by the table-top and street scene generators (not a public API).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/rng.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/raycast/ray_caster.h"
#include "datasets/scenes/resting_poses.h"

namespace perceptbench::scenes_internal {

struct PixelCounts {
  int all = 0;    // pixels hit by the object cast alone
  int visib = 0;  // of those, pixels where the full scene's first hit is the object
};
/// Pixel counts of one object (`alone` holds only it) in the full `scene`, camera T_world_cam.
PixelCounts CountPixels(const RayCaster& scene, const RayCaster& alone, uint16_t instance_id,
                        const CameraIntrinsics& K, const Pose& T_world_cam);

/// A model turned into a resting orientation: rotation about the model origin, the lowest point's
/// z after rotating, and the footprint circle (centre relative to the model origin, radius).
struct Oriented {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double min_z = 0.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};
Oriented Orient(const Mesh& mesh, const Eigen::Matrix3d& R);

/// Footprint circle on the support, world xy.
struct Footprint {
  Eigen::Vector2d c;
  double r;
};
bool OverlapsAny(const Footprint& f, const std::vector<Footprint>& placed, double gap);

/// Per-model data computed once per call: stable resting poses (unless upright) and validation.
struct PreparedModel {
  const CadModel* model = nullptr;
  int obj_id = 0;                    // 1-based index in the input list
  std::vector<RestingPose> resting;  // empty when upright
  RestingPoseWeighting weighting = RestingPoseWeighting::kFaceArea;  // how a pose is drawn from `resting`
};
Result<std::vector<PreparedModel>> PrepareModels(const std::vector<CadModel>& models, bool upright,
                                                 const RestingPoseOptions& resting,
                                                 const std::string& reserved_id);

/// The resting face of one object: drawn by the model's weighting (RestingPoseWeight), or the
/// upright pose (no draw) when the model has no resting poses. Drawn once per object, before its
/// positions are tried: redrawing the face with every rejected position would
/// favour faces with small footprints on a crowded table (measured on p01_table1_randomized's 0.7 x
/// 0.5 m table: 17 of 17 books on an edge and 17 of 17 open boxes on a side, against 78 % and 0 % +
/// 30 % of face area for those faces).
Eigen::Matrix3d DrawRestingFace(const PreparedModel& m, Rng& rng);

/// `R_rest` followed by a uniform random yaw about world z (one draw).
Eigen::Matrix3d WithRandomYaw(const Eigen::Matrix3d& R_rest, Rng& rng);

/// Which prepared model each object uses: -1 = each model once, in order; else n objects, object 0
/// is models[0] and the others are drawn uniformly.
std::vector<int> ChooseModels(int num_models, int num_objects, Rng& rng);

}  // namespace perceptbench::scenes_internal
