#include "datasets/scenes/ground_truth.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "datasets/scenes/placement_internal.h"

namespace perceptbench {

const CadModel* FindModel(const std::vector<CadModel>& models, const std::string& id) {
  for (const auto& m : models) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

Result<RayCaster> BuildSceneRayCaster(const Scene& scene, const std::vector<CadModel>& models,
                                      bool include_supports) {
  std::vector<std::pair<const Mesh*, Pose>> items;
  std::vector<uint16_t> ids;
  auto add = [&](const ObjectInstance& o, const char* kind) -> Status {
    const CadModel* m = FindModel(models, o.model_id);
    if (m == nullptr || m->mesh == nullptr) {
      return InvalidInput("scene '" + scene.id + "': " + kind + " model '" + o.model_id +
                          "' not among the given models");
    }
    items.emplace_back(m->mesh.get(), o.T_world_obj);
    ids.push_back(o.instance_id);
    return Status::Ok();
  };
  for (const auto& o : scene.objects) PB_RETURN_IF_ERROR(add(o, "object"));
  if (include_supports) {
    for (const auto& o : scene.supports) PB_RETURN_IF_ERROR(add(o, "support"));
  }
  return RayCaster::Build(items, ids);
}

namespace scenes_internal {

PixelCounts CountPixels(const RayCaster& scene, const RayCaster& alone, uint16_t instance_id,
                        const CameraIntrinsics& K, const Pose& T_world_cam) {
  PixelCounts counts;
  if (alone.num_triangles() == 0) return counts;
  // Only pixels inside the projection of the object's bounding box can see it.
  int u0 = 0, u1 = K.width - 1, v0 = 0, v1 = K.height - 1;
  const Pose T_cam_world = T_world_cam.inverse();
  bool all_in_front = true;
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  const Eigen::AlignedBox3d& b = alone.bounds();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p = T_cam_world * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
    if (p.z() <= 1e-6) {
      all_in_front = false;
      break;
    }
    const Eigen::Vector2d uv = K.Project(p);
    umin = std::min(umin, uv.x());
    umax = std::max(umax, uv.x());
    vmin = std::min(vmin, uv.y());
    vmax = std::max(vmax, uv.y());
  }
  if (all_in_front) {
    if (umax < 0 || vmax < 0 || umin > K.width - 1 || vmin > K.height - 1) return counts;
    u0 = std::max(0, static_cast<int>(std::floor(umin)));
    u1 = std::min(K.width - 1, static_cast<int>(std::ceil(umax)));
    v0 = std::max(0, static_cast<int>(std::floor(vmin)));
    v1 = std::min(K.height - 1, static_cast<int>(std::ceil(vmax)));
  }
  const Eigen::Matrix3d R = T_world_cam.linear();
  const Eigen::Vector3d o = T_world_cam.translation();
  using Pair = std::pair<long, long>;
  const Pair total = tbb::parallel_reduce(
      tbb::blocked_range<int>(v0, v1 + 1), Pair(0, 0),
      [&](const tbb::blocked_range<int>& rows, Pair acc) {
        for (int v = rows.begin(); v != rows.end(); ++v) {
          for (int u = u0; u <= u1; ++u) {
            const Eigen::Vector3d d = R * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
            if (!alone.Occluded(o, d, std::numeric_limits<double>::infinity())) continue;
            ++acc.first;
            const auto hit = scene.Cast(o, d);
            if (hit && hit->instance_id == instance_id) ++acc.second;
          }
        }
        return acc;
      },
      [](Pair a, Pair b) { return Pair(a.first + b.first, a.second + b.second); });
  counts.all = static_cast<int>(total.first);
  counts.visib = static_cast<int>(total.second);
  return counts;
}

}  // namespace scenes_internal

Result<std::vector<ObjectGroundTruth>> ComputeGroundTruth(const Scene& scene, int camera_index,
                                                          const CameraIntrinsics& K,
                                                          const std::vector<CadModel>& models) {
  if (camera_index < 0 || camera_index >= static_cast<int>(scene.T_world_cams.size())) {
    return InvalidInput("ComputeGroundTruth: scene '" + scene.id + "' has " +
                        std::to_string(scene.T_world_cams.size()) + " cameras, index " +
                        std::to_string(camera_index) + " requested");
  }
  if (K.width <= 0 || K.height <= 0 || !(K.fx > 0) || !(K.fy > 0)) {
    return InvalidInput("ComputeGroundTruth: invalid intrinsics");
  }
  for (size_t i = 0; i < scene.objects.size() + scene.supports.size(); ++i) {
    const uint16_t id_i = i < scene.objects.size() ? scene.objects[i].instance_id
                                                    : scene.supports[i - scene.objects.size()].instance_id;
    for (size_t j = 0; j < i; ++j) {
      const uint16_t id_j = j < scene.objects.size() ? scene.objects[j].instance_id
                                                      : scene.supports[j - scene.objects.size()].instance_id;
      if (id_i == id_j) {
        return InvalidInput("ComputeGroundTruth: scene '" + scene.id + "' uses instance_id " +
                            std::to_string(id_i) + " twice");
      }
    }
  }
  PB_ASSIGN_OR_RETURN(const RayCaster full, BuildSceneRayCaster(scene, models));
  const Pose& T_world_cam = scene.T_world_cams[camera_index];
  std::vector<ObjectGroundTruth> out;
  out.reserve(scene.objects.size());
  for (const auto& o : scene.objects) {
    const CadModel* m = FindModel(models, o.model_id);  // found above
    PB_ASSIGN_OR_RETURN(const RayCaster alone, RayCaster::Build({{m->mesh.get(), o.T_world_obj}}, {o.instance_id}));
    const scenes_internal::PixelCounts c = scenes_internal::CountPixels(full, alone, o.instance_id, K, T_world_cam);
    ObjectGroundTruth gt;
    gt.model_id = o.model_id;
    gt.obj_id = o.obj_id;
    gt.instance_id = o.instance_id;
    gt.T_cam_obj = T_world_cam.inverse() * o.T_world_obj;
    gt.px_count_all = c.all;
    gt.px_count_visib = c.visib;
    gt.visib_fract = c.all > 0 ? static_cast<double>(c.visib) / c.all : 0.0;
    out.push_back(gt);
  }
  return out;
}

}  // namespace perceptbench
