// Outdoor street scenes for the LIDAR (paper p03): a ground plane, objects standing on it at 3-40 m
// from the sensor with random yaw, and the sensor pose (issue 3, "Scenes").
//
// World frame: z up, ground at z = 0, sensor above the origin. Scene::T_world_cams[0] is the LIDAR's
// T_world_sensor (sensor frame x forward, y left, z up; see renderers/sensors/lidar_model.h), not a
// camera.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/scene.h"
#include "datasets/scenes/resting_poses.h"

namespace perceptbench {

struct StreetSceneParams {
  // -1: every input model once, in order; n >= 1: n objects, object 0 = models[0], others uniform.
  int num_objects = -1;
  double min_distance_m = 3.0;   // horizontal distance sensor -> footprint centre, metres (issue 3),
  double max_distance_m = 40.0;  // drawn uniformly in distance and azimuth
  double sensor_height_m = 1.73;  // Velodyne HDL-64E on the KITTI car (Geiger et al., IJRR 2013)
  double ground_size_m = 250.0;   // side of the square ground plane under the sensor (covers 120 m range)
  std::string ground_model_id = "ground";
  bool upright = true;  // outdoor models stand upright (random yaw); false: hull resting faces
  RestingPoseOptions resting;
  double min_gap_m = 0.5;            // between footprint circles, metres
  double sensor_clearance_m = 1.0;   // footprints keep this far from the sensor's vertical axis
  int max_placement_attempts = 500;  // random positions tried per object

  Status Validate() const;
  // The one field list of the params codec (datasets/core/params_codec.h): JSON keys = member names.
  template <class F>
  void VisitFields(F&& f) {
    f("num_objects", num_objects);
    f("min_distance_m", min_distance_m);
    f("max_distance_m", max_distance_m);
    f("sensor_height_m", sensor_height_m);
    f("ground_size_m", ground_size_m);
    f("ground_model_id", ground_model_id);
    f("upright", upright);
    f("resting", resting);
    f("min_gap_m", min_gap_m);
    f("sensor_clearance_m", sensor_clearance_m);
    f("max_placement_attempts", max_placement_attempts);
  }
};

/// The ground as a support model: a square plane (2 triangles, normal +z) of side ground_size_m.
CadModel MakeGroundModel(const StreetSceneParams& params);

/// Composes a street scene; deterministic for (models, params, seed), draws from
/// Rng(StreamSeed(seed, "street", "scene_composition")). Instance ids as in MakeTabletopScene;
/// supports = {ground}.
Result<Scene> MakeStreetScene(const std::vector<CadModel>& models, const StreetSceneParams& params, uint64_t seed);

}  // namespace perceptbench
