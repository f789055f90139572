// Rasterizer::ReadBack: the render targets into a RenderedView's images.
#include <cstdint>

#include "renderers/osmesa/gl_rasterizer.h"

namespace perceptbench::gl {

// GL row j = image row j (see Projection in gl_rasterizer.cpp).
RenderedView Rasterizer::ReadBack(const CameraIntrinsics& k, const Pose& T_world_cam, const RenderOptions& options) {
  RenderedView view;
  view.intrinsics = k;
  view.T_world_cam = T_world_cam;
  view.depth = DepthImage(k.width, k.height, 1);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
  gl_.ReadPixels(0, 0, k.width, k.height, GL_RED, GL_FLOAT, view.depth.data.data());
  if (options.rgb) {
    // GL_RGBA matches the RGBA8 target, which Mesa copies as it is; asking for GL_RGB instead takes
    // Mesa's general format conversion, which took ~60 % of a textured 640 x 480 view
    // (README, renderer speed).
    const size_t pixels = size_t(k.width) * k.height;
    rgba_scratch_.resize(pixels * 4);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_.ReadPixels(0, 0, k.width, k.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba_scratch_.data());
    view.rgb = RgbImage(k.width, k.height, 3);
    const uint8_t* in = rgba_scratch_.data();
    uint8_t* out = view.rgb.data.data();
    for (size_t i = 0; i < pixels; ++i, in += 4, out += 3) {
      out[0] = in[0];
      out[1] = in[1];
      out[2] = in[2];
    }
  }
  if (options.mask) {
    view.mask = MaskImage(k.width, k.height, 1);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT2);
    gl_.ReadPixels(0, 0, k.width, k.height, GL_RED_INTEGER, GL_UNSIGNED_SHORT, view.mask.data.data());
  }
  if (options.normals) {
    view.normals = NormalImage(k.width, k.height, 3);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT3);
    gl_.ReadPixels(0, 0, k.width, k.height, GL_RGB, GL_FLOAT, view.normals.data.data());
  }
  return view;
}

}  // namespace perceptbench::gl
