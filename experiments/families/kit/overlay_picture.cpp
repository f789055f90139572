#include "experiments/families/kit/overlay_picture.h"

#include <algorithm>
#include <cmath>

#include "datasets/image_png.h"
#include "renderers/renderer.h"

namespace perceptbench::experiments::kit {

RgbImage ScenePicture(const RgbImage& rgb, const DepthImage& depth) {
  if (!rgb.empty()) return rgb;
  RgbImage out(depth.width, depth.height, 3, 0);
  float near = 0, far = 0;
  bool any = false;
  for (float z : depth.data) {
    if (!(z > 0) || !std::isfinite(z)) continue;
    near = any ? std::min(near, z) : z;
    far = any ? std::max(far, z) : z;
    any = true;
  }
  const float span = far > near ? far - near : 1.0f;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.at(u, v);
      if (!(z > 0) || !std::isfinite(z)) continue;
      // Near 230, far 60: every return stays distinguishable from "no return" (black).
      const auto grey = static_cast<uint8_t>(std::lround(230.0f - 170.0f * (z - near) / span));
      for (int c = 0; c < 3; ++c) out.at(u, v, c) = grey;
    }
  }
  return out;
}

Rgb PixelAt(const RgbImage& image, int u, int v) {
  return {image.at(u, v, 0), image.at(u, v, 1), image.at(u, v, 2)};
}

namespace {

void Paint(int u, int v, Rgb c, RgbImage* image) {
  image->at(u, v, 0) = c.r;
  image->at(u, v, 1) = c.g;
  image->at(u, v, 2) = c.b;
}

void CheckSameSize(const MaskImage& labels, const RgbImage& image) {
  PB_CHECK(labels.width == image.width && labels.height == image.height && image.channels == 3);
}

/// Whether a pixel within `r` (Chebyshev) of (u, v) is outside the region or the image.
bool NearBoundary(const MaskImage& labels, uint16_t id, int u, int v, int r) {
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      const int x = u + du, y = v + dv;
      if (x < 0 || y < 0 || x >= labels.width || y >= labels.height) return true;
      if (labels.at(x, y) != id) return true;
    }
  }
  return false;
}

}  // namespace

void TintRegion(const MaskImage& labels, uint16_t id, Rgb colour, double alpha, RgbImage* image) {
  CheckSameSize(labels, *image);
  const double a = std::clamp(alpha, 0.0, 1.0);
  const uint8_t target[3] = {colour.r, colour.g, colour.b};
  for (int v = 0; v < labels.height; ++v) {
    for (int u = 0; u < labels.width; ++u) {
      if (labels.at(u, v) != id) continue;
      for (int c = 0; c < 3; ++c) {
        uint8_t& p = image->at(u, v, c);
        p = static_cast<uint8_t>(std::lround((1.0 - a) * p + a * target[c]));
      }
    }
  }
}

int OutlineRegion(const MaskImage& labels, uint16_t id, Rgb colour, int thickness_px, RgbImage* image) {
  CheckSameSize(labels, *image);
  const int r = std::max(1, thickness_px);
  int painted = 0;
  for (int v = 0; v < labels.height; ++v) {
    for (int u = 0; u < labels.width; ++u) {
      if (labels.at(u, v) != id || !NearBoundary(labels, id, u, v, r)) continue;
      Paint(u, v, colour, image);
      ++painted;
    }
  }
  return painted;
}

RgbImage Downscale(const RgbImage& image, int max_width) {
  if (image.width <= max_width || max_width < 1) return image;
  const int w = max_width;
  const int h = std::max(1, static_cast<int>(std::lround(double(image.height) * w / image.width)));
  RgbImage out(w, h, 3, 0);
  for (int y = 0; y < h; ++y) {
    const int v0 = y * image.height / h, v1 = std::max(v0 + 1, (y + 1) * image.height / h);
    for (int x = 0; x < w; ++x) {
      const int u0 = x * image.width / w, u1 = std::max(u0 + 1, (x + 1) * image.width / w);
      for (int c = 0; c < 3; ++c) {
        long sum = 0;
        for (int v = v0; v < v1; ++v) {
          for (int u = u0; u < u1; ++u) sum += image.at(u, v, c);
        }
        out.at(x, y, c) = static_cast<uint8_t>(std::lround(double(sum) / ((v1 - v0) * (u1 - u0))));
      }
    }
  }
  return out;
}

Result<MaskImage> RenderModelMask(WorkerContext& context, const std::string& mesh_key, const Mesh& mesh,
                                  const CameraIntrinsics& intrinsics, const Pose& T_cam_obj, uint16_t id) {
  PB_ASSIGN_OR_RETURN(const MeshHandle handle, context.UploadOnce(mesh_key, mesh));
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  RenderOptions options;
  options.rgb = false;
  PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(intrinsics, T_cam_obj.inverse(),
                                                          {RenderItem{handle, Pose::Identity(), id}}, options));
  return std::move(view.mask);
}

std::string ThumbnailPath(const std::string& picture_path) {
  const std::string ext = ".png";
  const bool png = picture_path.size() >= ext.size() &&
                   picture_path.compare(picture_path.size() - ext.size(), ext.size(), ext) == 0;
  return (png ? picture_path.substr(0, picture_path.size() - ext.size()) : picture_path) + ".thumb.png";
}

Result<std::string> WritePicture(WorkerContext& context, const std::string& stem, const RgbImage& image) {
  PB_ASSIGN_OR_RETURN(const std::string png, EncodeRgbPng(image));
  PB_ASSIGN_OR_RETURN(const std::string thumb, EncodeRgbPng(Downscale(image, kThumbnailWidth)));
  PB_ASSIGN_OR_RETURN(std::string path, context.WriteArtifact(stem + ".png", png));
  PB_RETURN_IF_ERROR(context.WriteArtifact(stem + ".thumb.png", thumb).status());
  return path;
}

}  // namespace perceptbench::experiments::kit
