// Renderer interface. Backends (osmesa/, later egl/) implement it; rendering is deterministic and
// noise-free, sensor models (renderers/sensors/) add noise afterwards with their own seed.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "renderers/camera.h"

namespace perceptbench {

/// Handle to a mesh uploaded to the renderer (GPU buffers). Valid for the renderer that made it.
using MeshHandle = int;

/// One object instance in a scene to render.
struct RenderItem {
  MeshHandle mesh = -1;
  Pose T_world_obj = Pose::Identity();  // model frame -> world frame
  uint16_t instance_id = 1;             // written into the mask; 0 is reserved for background
};

struct RenderOptions {
  bool rgb = true;
  bool mask = true;
  bool normals = false;
  double z_near_m = 0.05;  // metres; depth outside [z_near, z_far] is 0 (no return)
  double z_far_m = 20.0;
  Eigen::Vector3f background_rgb = Eigen::Vector3f::Zero();  // [0, 1]
  /// Directional light in the camera frame, pointing from the light towards the scene.
  Eigen::Vector3f light_dir_cam = Eigen::Vector3f(0.3f, 0.5f, 1.0f).normalized();
  float ambient = 0.35f;  // Lambert shading: ambient + (1 - ambient) * max(0, n . -l)
};

/// What one render produces. Depth is exact eye-space z in metres (float), 0 = no return.
struct RenderedView {
  CameraIntrinsics intrinsics;
  Pose T_world_cam = Pose::Identity();
  DepthImage depth;    // metres
  RgbImage rgb;        // empty unless options.rgb
  MaskImage mask;      // empty unless options.mask
  NormalImage normals; // camera frame; empty unless options.normals
};

/// Thread safety: a Renderer instance is NOT thread-safe and must be used only by the thread that
/// created it (it owns a GL context). Use one renderer per worker thread.
class Renderer {
 public:
  virtual ~Renderer() = default;
  /// Backend name and GL strings, e.g. "osmesa (llvmpipe (LLVM 15.0.6, 256 bits), 4.5 Mesa 22.3.6)".
  virtual std::string Description() const = 0;
  /// Uploads a mesh (validated) into GPU buffers.
  virtual Result<MeshHandle> Upload(const Mesh& mesh) = 0;
  /// Renders the items seen by a camera at T_world_cam.
  virtual Result<RenderedView> Render(const CameraIntrinsics& intrinsics, const Pose& T_world_cam,
                                      const std::vector<RenderItem>& items,
                                      const RenderOptions& options = {}) = 0;
};

}  // namespace perceptbench
