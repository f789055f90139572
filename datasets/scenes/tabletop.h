// Table-top scenes: a table (a box whose top is the support plane), objects dropped into stable
// resting poses without interpenetration, controllable clutter and occlusion, and cameras placed
// like a robot head (issue 3, "Scenes").
//
// World frame: z up, floor at z = 0, table top at z = table_height_m, table centred on the z axis.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/scene.h"
#include "datasets/scenes/resting_poses.h"

namespace perceptbench {

struct TabletopSceneParams {
  // --- table (typical furniture sizes; no paper gives them) ---
  double table_height_m = 0.75;     // top surface above the floor, metres
  double table_size_x_m = 1.2;      // metres
  double table_size_y_m = 0.8;      // metres
  double table_thickness_m = 0.04;  // metres
  std::string table_model_id = "table";  // id of the support model (MakeTableModel); not a model id

  // --- objects and clutter ---
  // -1: place every input model once, in input order; n >= 1: n objects, object 0 is models[0] (the
  // target) and the others are drawn uniformly (with replacement) from all models.
  int num_objects = -1;
  // true: keep each model's canonical +z up (the CAD library's upright pose), random yaw only;
  // false: a stable face of the convex hull, drawn with probability proportional to its area.
  bool upright = false;
  RestingPoseOptions resting;
  double edge_margin_m = 0.02;  // footprint circles stay this far inside the table edge
  double min_gap_m = 0.005;     // gap between footprint circles (no interpenetration)
  int max_placement_attempts = 200;  // random positions tried per object

  // --- occlusion of the target (object 0) in camera 0 ---
  int num_occluders = 0;  // objects 1..num_occluders are placed between the target and camera 0
  double occluder_max_gap_m = 0.15;  // their footprint lies within this gap in front of the target's
  double target_visib_fract_min = 0.0;  // accept a scene only if the target's visible fraction in
  double target_visib_fract_max = 1.0;  // camera 0 lies in [min, max] (checked when not [0, 1])
  CameraIntrinsics visibility_intrinsics = CameraIntrinsics::KinectV1(320, 240);  // for that check
  int max_scene_attempts = 100;  // whole-scene resamples before giving up

  // --- cameras (robot head, issue 3) ---
  int num_cameras = 1;
  double camera_height_min_m = 1.2;  // eye height above the floor, metres
  double camera_height_max_m = 1.6;
  double camera_tilt_min_deg = 30.0;  // optical axis below the horizontal, degrees
  double camera_tilt_max_deg = 60.0;
  // Each camera looks at the target's centre of mass from a uniform random azimuth; roll is zero.

  /// Ok, or a message naming the offending field.
  Status Validate() const;
  // The one field list of the params codec (datasets/core/params_codec.h): JSON keys = member names.
  template <class F>
  void VisitFields(F&& f) {
    f("table_height_m", table_height_m);
    f("table_size_x_m", table_size_x_m);
    f("table_size_y_m", table_size_y_m);
    f("table_thickness_m", table_thickness_m);
    f("table_model_id", table_model_id);
    f("num_objects", num_objects);
    f("upright", upright);
    f("resting", resting);
    f("edge_margin_m", edge_margin_m);
    f("min_gap_m", min_gap_m);
    f("max_placement_attempts", max_placement_attempts);
    f("num_occluders", num_occluders);
    f("occluder_max_gap_m", occluder_max_gap_m);
    f("target_visib_fract_min", target_visib_fract_min);
    f("target_visib_fract_max", target_visib_fract_max);
    f("visibility_intrinsics", visibility_intrinsics);
    f("max_scene_attempts", max_scene_attempts);
    f("num_cameras", num_cameras);
    f("camera_height_min_m", camera_height_min_m);
    f("camera_height_max_m", camera_height_max_m);
    f("camera_tilt_min_deg", camera_tilt_min_deg);
    f("camera_tilt_max_deg", camera_tilt_max_deg);
  }
};

/// The table as a support model: a box of the table's size, centred in its model frame, grey-brown.
CadModel MakeTableModel(const TabletopSceneParams& params);

/// Composes a table-top scene. Deterministic for (models, params, seed); draws come from
/// Rng(StreamSeed(seed, "tabletop", "scene_composition")). Scene::objects[i] has instance_id i + 1
/// and obj_id = 1 + index of its model in `models`; Scene::supports = {the table}, instance_id
/// objects.size() + 1; Scene::T_world_cams = the cameras (camera frame x right, y down, z forward).
/// Errors: bad params or models (named), or no valid arrangement within the attempt limits.
Result<Scene> MakeTabletopScene(const std::vector<CadModel>& models, const TabletopSceneParams& params,
                                uint64_t seed);

}  // namespace perceptbench
