#include "renderers/views/image_truth.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace perceptbench {

PixelBox BoundingBox(const BinaryMask& mask) {
  PixelBox box;
  box.u_min = mask.width;
  box.v_min = mask.height;
  for (int v = 0; v < mask.height; ++v) {
    for (int u = 0; u < mask.width; ++u) {
      if (!mask.data[size_t(v) * mask.width + u]) continue;
      box.u_min = std::min(box.u_min, u), box.u_max = std::max(box.u_max, u);
      box.v_min = std::min(box.v_min, v), box.v_max = std::max(box.v_max, v);
    }
  }
  if (box.u_max < 0) box = PixelBox();
  return box;
}

std::vector<PixelBox> InstanceBoxes(const MaskImage& mask, uint16_t max_id) {
  std::vector<PixelBox> boxes(size_t(max_id) + 1);
  for (int v = 0; v < mask.height; ++v) {
    for (int u = 0; u < mask.width; ++u) {
      const uint16_t id = mask.data[size_t(v) * mask.width + u];
      if (id <= max_id) boxes[id].Extend(u, v);
    }
  }
  return boxes;
}

ObjectImageTruth ImageTruthFromMasks(const MaskImage& scene_mask, const MaskImage& solo_mask, uint16_t instance_id) {
  PB_CHECK(scene_mask.width == solo_mask.width && scene_mask.height == solo_mask.height);
  ObjectImageTruth t;
  t.instance_id = instance_id;
  t.mask_visible = BinaryMask(scene_mask.width, scene_mask.height, 1, 0);
  t.mask_amodal = BinaryMask(scene_mask.width, scene_mask.height, 1, 0);
  for (size_t i = 0; i < scene_mask.data.size(); ++i) {
    t.mask_amodal.data[i] = solo_mask.data[i] == instance_id;
    t.mask_visible.data[i] = scene_mask.data[i] == instance_id && t.mask_amodal.data[i];
    t.px_amodal += t.mask_amodal.data[i];
    t.px_visible += t.mask_visible.data[i];
  }
  t.box_visible = BoundingBox(t.mask_visible);
  t.box_amodal = BoundingBox(t.mask_amodal);
  t.visible_fraction = t.px_amodal > 0 ? double(t.px_visible) / t.px_amodal : 0.0;
  return t;
}

Result<std::vector<ObjectImageTruth>> ComputeImageTruth(Renderer& renderer, const CameraIntrinsics& intrinsics,
                                                        const Pose& T_world_cam, const std::vector<RenderItem>& items,
                                                        const RenderOptions& options) {
  RenderOptions masks = options;
  masks.rgb = false;
  masks.normals = false;
  masks.mask = true;
  PB_ASSIGN_OR_RETURN(const RenderedView scene, renderer.Render(intrinsics, T_world_cam, items, masks));
  std::vector<ObjectImageTruth> truths;
  for (const RenderItem& item : items) {
    if (item.instance_id == 0) continue;
    PB_ASSIGN_OR_RETURN(const RenderedView solo, renderer.Render(intrinsics, T_world_cam, {item}, masks));
    truths.push_back(ImageTruthFromMasks(scene.mask, solo.mask, item.instance_id));
  }
  return truths;
}

Status CorrespondenceParams::Validate() const {
  if (stride < 1) return InvalidInput("stride: must be >= 1 (got " + std::to_string(stride) + ")");
  if (!(depth_tolerance_rel > 0 && depth_tolerance_rel < 1)) {
    return InvalidInput("depth_tolerance_rel: must be in (0, 1)");
  }
  return Status::Ok();
}

Result<std::vector<PixelCorrespondence>> DepthCorrespondences(const RenderedView& a, const RenderedView& b,
                                                              const CorrespondenceParams& params) {
  PB_RETURN_IF_ERROR(params.Validate().WithContext("DepthCorrespondences"));
  for (const RenderedView* view : {&a, &b}) {
    if (view->depth.width != view->intrinsics.width || view->depth.height != view->intrinsics.height) {
      return InvalidInput("DepthCorrespondences: depth image size differs from the view's intrinsics");
    }
  }
  const bool has_mask = a.mask.width == a.depth.width && a.mask.height == a.depth.height;
  const Pose T_b_a = b.T_world_cam.inverse() * a.T_world_cam;
  std::vector<PixelCorrespondence> out;
  for (int v = 0; v < a.depth.height; v += params.stride) {
    for (int u = 0; u < a.depth.width; u += params.stride) {
      const float z_a = a.depth.at(u, v);
      if (!(z_a > 0) || !std::isfinite(z_a)) continue;
      const Eigen::Vector3d X_b = T_b_a * a.intrinsics.Unproject(u, v, z_a);
      if (X_b.z() <= 0) continue;
      const Eigen::Vector2d q = b.intrinsics.Project(X_b);
      const long ub = std::lround(q.x()), vb = std::lround(q.y());
      if (ub < 0 || vb < 0 || ub >= b.depth.width || vb >= b.depth.height) continue;
      const float z_b = b.depth.at(int(ub), int(vb));
      if (!(z_b > 0) || std::abs(z_b - X_b.z()) > params.depth_tolerance_rel * X_b.z()) continue;
      out.push_back({u, v, float(q.x()), float(q.y()), has_mask ? a.mask.at(u, v) : uint16_t(0)});
    }
  }
  return out;
}

}  // namespace perceptbench
