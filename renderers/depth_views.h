// Many small depth-only views of one mesh (p10's rendered particle likelihood, issue 24 "Speed"):
// the same intrinsics from many camera poses, depth read back for every view. Three ways to draw them
// on one GL context, with the same depth image per view (renderers/osmesa/gl_depth_views.cpp):
//   kOnePerDraw  a clear, a draw and a read-back per view (what Renderer::Render does);
//   kAtlas       the views as tiles of one framebuffer: per view a viewport (and scissor) and a draw of
//                the parts of the mesh its frustum meets, one clear and one read-back for all;
//   kInstanced   tiles too, but one instanced draw per batch of views: gl_InstanceID picks the view's
//                camera from a uniform block and its tile (clip distances keep it inside the tile);
//                no frustum culling per view.
// tests/bench/p10_rgbd_mcl/ measures the three (README, p10_rgbd_mcl_bench).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "renderers/renderer.h"

namespace perceptbench {

enum class DepthViewsMethod { kOnePerDraw, kAtlas, kInstanced };

/// "one_per_draw", "atlas", "instanced".
std::string DepthViewsMethodName(DepthViewsMethod method);

/// Thread safety as Renderer: one instance per thread, used by the thread that created it.
class DepthViewRenderer {
 public:
  virtual ~DepthViewRenderer() = default;
  /// Uploads a mesh (validated) for RenderDepthViews.
  virtual Result<MeshHandle> Upload(const Mesh& mesh) = 0;
  /// The depth (eye-space z in metres as RenderedView::depth; 0 = no return) of `mesh` seen through
  /// `intrinsics` from each T_world_cams[i], view-major: (*depth)[(i * height + v) * width + u].
  /// Only z_near_m and z_far_m of `options` are used. Errors as Renderer::Render (bad intrinsics,
  /// handle or pose).
  virtual Status RenderDepthViews(const CameraIntrinsics& intrinsics, const std::vector<Pose>& T_world_cams,
                                  MeshHandle mesh, DepthViewsMethod method, std::vector<float>* depth,
                                  const RenderOptions& options = {}) = 0;
};

/// The project's off-screen depth-view renderer (OSMesa; defined by the OSMesa backend beside
/// CreateOffscreenRenderer). Errors as CreateOsmesaRenderer.
Result<std::unique_ptr<DepthViewRenderer>> CreateOffscreenDepthViewRenderer();

}  // namespace perceptbench
