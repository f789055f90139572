// What a render produces (RenderedView) and the options of a render request (RenderOptions): data
// types of the bottom layer, so the cache, BOP writer and ray caster need no renderer. The renderer
// interface is renderers/renderer.h.
#pragma once

#include <Eigen/Core>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"

namespace perceptbench {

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

}  // namespace perceptbench
