// Scenes and ground truth: which models sit where, and what each rendered frame shows of them.
// Frames: world (table-top: z up, table surface at z = table_height_m), camera (x right, y down, z forward).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// One placed object.
struct ObjectInstance {
  std::string model_id;             // CadModel::id
  int obj_id = 0;                   // BOP integer object id (1-based, per library)
  uint16_t instance_id = 1;         // mask value; unique within a scene, 0 = background
  Pose T_world_obj = Pose::Identity();
};

/// A static arrangement of objects (plus an optional support such as a table or ground plane).
struct Scene {
  std::string id;                        // stable, e.g. "tabletop_0007"
  std::vector<ObjectInstance> objects;
  std::vector<ObjectInstance> supports;  // table, ground: rendered but not targets (instance ids too)
  std::vector<Pose> T_world_cams;        // camera poses that view this scene
};

/// Ground truth of one object in one frame (BOP scene_gt.json + scene_gt_info.json fields).
struct ObjectGroundTruth {
  std::string model_id;
  int obj_id = 0;
  uint16_t instance_id = 1;
  Pose T_cam_obj = Pose::Identity();  // model frame -> camera frame (BOP cam_R_m2c, cam_t_m2c)
  int px_count_all = 0;               // pixels of the object rendered alone
  int px_count_visib = 0;             // pixels visible in the full scene
  double visib_fract = 0.0;           // px_count_visib / px_count_all (0 when px_count_all = 0)
};

}  // namespace perceptbench
