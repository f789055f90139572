// What a render produces (RenderedView) and the options of a render request (RenderOptions): data
// types of the bottom layer, so the cache, BOP writer and ray caster need no renderer. The renderer
// interface is renderers/renderer.h.
#pragma once

#include <Eigen/Core>

#include <array>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench {

/// How textures are sampled when a texel is smaller or larger than a pixel.
enum class TextureFilter {
  kNearest,    // nearest texel, no mipmaps: aliases (moire) wherever the texture is minified
  kBilinear,   // bilinear on the full-resolution level, no mipmaps: aliases when minified > 2x
  kTrilinear,  // bilinear on the two nearest mipmap levels, blended (GL_LINEAR_MIPMAP_LINEAR)
};
inline std::array<std::pair<TextureFilter, const char*>, 3> EnumNames(TextureFilter) {
  return {{{TextureFilter::kNearest, "nearest"}, {TextureFilter::kBilinear, "bilinear"},
           {TextureFilter::kTrilinear, "trilinear"}}};
}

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
  /// Light colour times intensity, linear per-channel multipliers of the shaded albedo (the result is
  /// clamped to 1 per channel): rgb = albedo * (ambient + (1 - ambient) max(0, n . -l)) * light_rgb.
  Eigen::Vector3f light_rgb = Eigen::Vector3f::Ones();
  TextureFilter texture_filter = TextureFilter::kTrilinear;
  /// Anisotropic filtering (GL_EXT_texture_filter_anisotropic) of trilinear textures: up to this many
  /// samples along the pixel footprint's long axis, capped by the GL's maximum; 1 = isotropic (and the
  /// value used where the GL lacks the extension). Sharper than trilinear at grazing angles.
  float max_anisotropy = 1.0f;
};

/// Lighting of a render as experiment parameters (paper p15 Table III (d) "altered lighting"; issue 15):
/// a directional light of a colour and an intensity, and an ambient share. Plain numbers so the params
/// codec reads them from experiment files; ApplyTo writes them into RenderOptions.
struct LightingParams {
  std::vector<double> direction_cam = {0.3, 0.5, 1.0};  // camera frame, from the light towards the scene (normalised)
  double intensity = 1.0;                               // multiplier of the light colour, >= 0
  std::vector<double> colour = {1.0, 1.0, 1.0};         // linear RGB multipliers, each >= 0
  double ambient = 0.35;                                // in [0, 1]; Lambert shading as RenderOptions::ambient
  /// Names the bad field (3 finite components, a non-zero direction, non-negative colour and intensity).
  Status Validate() const;
  /// Sets light_dir_cam (normalised), light_rgb = colour * intensity and ambient.
  void ApplyTo(RenderOptions* options) const;
  template <class F>
  void VisitFields(F&& f) {
    f("direction_cam", direction_cam);
    f("intensity", intensity);
    f("colour", colour);
    f("ambient", ambient);
  }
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
