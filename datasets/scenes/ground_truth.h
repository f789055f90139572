// Ground truth of composed scenes by CPU ray casting (no GL context needed): per-object pose in the
// camera, pixel counts and visible fraction, BOP scene_gt / scene_gt_info semantics.
#pragma once

#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/raycast/ray_caster.h"
#include "datasets/scene.h"

namespace perceptbench {

/// The CadModel with this id, or nullptr.
const CadModel* FindModel(const std::vector<CadModel>& models, const std::string& id);

/// A ray caster over the scene's objects (and supports, if asked), each tagged with its
/// ObjectInstance::instance_id. `models` must hold every referenced model id (for supports, append
/// MakeTableModel / MakeGroundModel); an unknown id is an error naming it.
Result<RayCaster> BuildSceneRayCaster(const Scene& scene, const std::vector<CadModel>& models,
                                      bool include_supports = true);

/// Ground truth for every object of scene.objects (in order) seen by camera `camera_index`:
/// T_cam_obj = T_world_cam^-1 T_world_obj; px_count_all = pixels whose centre ray hits the object
/// when it is cast alone (within the image); px_count_visib = pixels where it is the first surface
/// in the full scene (objects and supports); visib_fract = visib / all (0 if all = 0). Exact
/// first-hit visibility (BOP's 15 mm depth tolerance is not needed without sensor noise).
/// Errors: camera index out of range, unknown model ids, invalid meshes.
Result<std::vector<ObjectGroundTruth>> ComputeGroundTruth(const Scene& scene, int camera_index,
                                                          const CameraIntrinsics& intrinsics,
                                                          const std::vector<CadModel>& models);

}  // namespace perceptbench
