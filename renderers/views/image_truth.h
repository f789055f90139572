// 2D ground truth of rendered views (issue 15), what image-space evaluators need:
//  - per object and view: visible and amodal bounding boxes, masks and the visible fraction
//    (BOP scene_gt_info semantics: amodal = the object rendered alone, within the image; visible = its
//    pixels in the full scene, where it is the first surface);
//  - for two views of one scene: the pixel-to-pixel correspondences implied by depth and camera poses,
//    with occlusion (keypoint repeatability and matching score without the planar-homography
//    assumption of the Oxford benchmark, Mikolajczyk et al. IJCV 2005).
// Frames: camera x right, y down, z forward, metres; pixel (u, v) centres at integer coordinates.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "renderers/renderer.h"

namespace perceptbench {

/// 1 where set, 0 elsewhere.
using BinaryMask = Image<uint8_t>;

/// Inclusive pixel bounds; empty (u_max < u_min) when no pixel is set.
struct PixelBox {
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;
  bool empty() const { return u_max < u_min || v_max < v_min; }
  /// Grows the box to hold pixel (u, v) (an empty box becomes that pixel).
  void Extend(int u, int v) {
    if (empty()) {
      u_min = u_max = u, v_min = v_max = v;
      return;
    }
    u_min = std::min(u_min, u), u_max = std::max(u_max, u), v_min = std::min(v_min, v), v_max = std::max(v_max, v);
  }
  int width() const { return empty() ? 0 : u_max - u_min + 1; }
  int height() const { return empty() ? 0 : v_max - v_min + 1; }
};

/// Ground truth of one object in one view.
struct ObjectImageTruth {
  uint16_t instance_id = 0;
  BinaryMask mask_visible, mask_amodal;
  PixelBox box_visible, box_amodal;
  int px_visible = 0, px_amodal = 0;
  double visible_fraction = 0;  // px_visible / px_amodal, 0 when px_amodal is 0
};

/// The bounding box of the set pixels of `mask`.
PixelBox BoundingBox(const BinaryMask& mask);

/// The bounding box of every instance id 0..max_id of an instance mask, in one pass (index = id; ids
/// above max_id are ignored).
std::vector<PixelBox> InstanceBoxes(const MaskImage& mask, uint16_t max_id);

/// Truth of object `instance_id` from the full scene's instance mask and the object's solo mask
/// (instance id where the object rendered alone covers a pixel, 0 elsewhere). Sizes must match (checked).
ObjectImageTruth ImageTruthFromMasks(const MaskImage& scene_mask, const MaskImage& solo_mask, uint16_t instance_id);

/// Renders the scene (mask only) and every item alone, and returns the truth of every item with a
/// non-zero instance id, in item order. Errors as Renderer::Render.
Result<std::vector<ObjectImageTruth>> ComputeImageTruth(Renderer& renderer, const CameraIntrinsics& intrinsics,
                                                        const Pose& T_world_cam, const std::vector<RenderItem>& items,
                                                        const RenderOptions& options = {});

/// A pixel of view a and where the same surface point appears in view b (sub-pixel, not rounded).
struct PixelCorrespondence {
  int u_a = 0, v_a = 0;      // pixel of view a
  float u_b = 0, v_b = 0;    // projection of its surface point into view b, pixels
  uint16_t instance_id = 0;  // view a's mask at (u_a, v_a); 0 when a has no mask
};

struct CorrespondenceParams {
  int stride = 1;  // pixels of a tested: every stride-th column and row
  // Visibility in b: the depth b renders at the pixel nearest to the projection must agree with the
  // point's z in b within this fraction of that z (1%: above the depth change across half a pixel on
  // surfaces up to ~80 degrees incidence at 525 px; a choice, not from a paper).
  double depth_tolerance_rel = 0.01;
  /// Names the bad field.
  Status Validate() const;
};

/// For each pixel p of a with depth z_a > 0: X_world = T_world_cam_a unproject(p, z_a); q = its
/// projection into b. Kept when X is in front of b, q's nearest pixel is inside b's image, and b's
/// depth there is within depth_tolerance_rel of X's z in b (else X is occluded or off b's surface).
/// Uses each view's intrinsics, T_world_cam and depth (exact renderer depth: no sensor noise).
Result<std::vector<PixelCorrespondence>> DepthCorrespondences(const RenderedView& a, const RenderedView& b,
                                                              const CorrespondenceParams& params = {});

}  // namespace perceptbench
