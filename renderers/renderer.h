// Renderer interface. Backends (osmesa/, later egl/) implement it; rendering is deterministic and
// noise-free, sensor models (renderers/sensors/) add noise afterwards with their own seed.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/rendered_view.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// Handle to a mesh uploaded to the renderer (GPU buffers). Valid for the renderer that made it.
using MeshHandle = int;

/// One object instance in a scene to render.
struct RenderItem {
  MeshHandle mesh = -1;
  Pose T_world_obj = Pose::Identity();  // model frame -> world frame
  uint16_t instance_id = 1;             // written into the mask; 0 is reserved for background
};

/// What one Render drew (for benchmarks and the culling tests; no effect on the images).
struct RenderStats {
  int64_t triangles_total = 0;      // triangles of every item's mesh
  int64_t triangles_submitted = 0;  // triangles drawn after view-frustum culling
  int items_drawn = 0;              // items with at least one triangle drawn
  int draw_ranges = 0;              // runs of consecutive triangles submitted
};

/// Thread safety: a Renderer instance is NOT thread-safe and must be used only by the thread that
/// created it (it owns a GL context). Use one renderer per worker thread.
class Renderer {
 public:
  virtual ~Renderer() = default;
  /// Backend name and GL strings, e.g. "osmesa (llvmpipe (LLVM 15.0.6, 256 bits), 4.5 Mesa 22.3.6)".
  virtual std::string Description() const = 0;
  /// Largest RenderOptions::max_anisotropy that has an effect (1 = no anisotropic texture filtering).
  virtual float MaxTextureAnisotropy() const { return 1.0f; }
  /// Uploads a mesh (validated) into GPU buffers.
  virtual Result<MeshHandle> Upload(const Mesh& mesh) = 0;
  /// Renders the items seen by a camera at T_world_cam.
  virtual Result<RenderedView> Render(const CameraIntrinsics& intrinsics, const Pose& T_world_cam,
                                      const std::vector<RenderItem>& items,
                                      const RenderOptions& options = {}) = 0;
  /// What the last successful Render drew; zeros for a backend that does not count.
  virtual RenderStats LastRenderStats() const { return {}; }
};

/// The project's off-screen renderer with default options (OSMesa, renderers/osmesa/osmesa_renderer.h;
/// defined there): for code that may see only this interface (methods/). Errors as CreateOsmesaRenderer.
Result<std::unique_ptr<Renderer>> CreateOffscreenRenderer();

}  // namespace perceptbench
