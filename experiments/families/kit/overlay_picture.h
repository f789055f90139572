// Pictures of a trial with its estimates drawn over the scene (issue 16 "Pictures"): the scene image
// (its RGB, or its depth shaded), regions of a label image tinted and outlined, the mask of a model
// rendered at an estimated pose, and a picture written as a trial artifact with a small thumbnail
// beside it for report.html's gallery (reports::Gallery). Used by p01's recognition and segmentation
// families; any family (mapping, issue 14) draws through the same calls.
#pragma once

#include <cstdint>
#include <string>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "experiments/runner/worker_context.h"

namespace perceptbench::experiments::kit {

/// An 8-bit RGB colour.
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};
/// The colours every gallery uses: an estimate the family judges correct, one it judges wrong, and
/// something the method missed (no estimate).
inline constexpr Rgb kCorrectColour{0, 200, 0};
inline constexpr Rgb kWrongColour{230, 0, 0};
inline constexpr Rgb kMissedColour{255, 200, 0};

/// The scene as a picture: `rgb` when it is not empty, else `depth` (metres, 0 = no return) shaded grey
/// from near (light) to far (dark) over its own range of returns, no return black.
RgbImage ScenePicture(const RgbImage& rgb, const DepthImage& depth);
/// The colour of pixel (u, v).
Rgb PixelAt(const RgbImage& image, int u, int v);

/// Blends `colour` into every pixel where labels == id: out = (1 - alpha) x pixel + alpha x colour.
/// `labels` and `image` have the same size (checked); alpha in [0, 1].
void TintRegion(const MaskImage& labels, uint16_t id, Rgb colour, double alpha, RgbImage* image);
/// Paints `colour` on the region's outline: the pixels where labels == id that have a pixel within
/// `thickness_px` (Chebyshev distance) outside the region or outside the image. Returns how many were
/// painted (0: no region).
int OutlineRegion(const MaskImage& labels, uint16_t id, Rgb colour, int thickness_px, RgbImage* image);
/// The image shrunk to at most `max_width` pixels wide (aspect kept) by averaging the source pixels
/// under each target pixel; returned unchanged when it is already that narrow.
RgbImage Downscale(const RgbImage& image, int max_width);

/// The silhouette of `mesh` alone at T_cam_obj (camera <- model, metres) seen with `intrinsics`, as a
/// label image holding `id` on the model's pixels and 0 elsewhere; the mesh is uploaded once per
/// renderer under `mesh_key`.
Result<MaskImage> RenderModelMask(WorkerContext& context, const std::string& mesh_key, const Mesh& mesh,
                                  const CameraIntrinsics& intrinsics, const Pose& T_cam_obj, uint16_t id = 1);

/// Width in pixels of the thumbnails WritePicture writes (report.html shows them in its gallery).
inline constexpr int kThumbnailWidth = 200;
/// The artifact path of a picture's thumbnail: "<stem>.thumb.png" beside "<stem>.png".
std::string ThumbnailPath(const std::string& picture_path);
/// Writes `image` as the trial artifact `<stem>.png` and its thumbnail (Downscale to kThumbnailWidth)
/// as `<stem>.thumb.png`; returns the picture's path relative to the experiment folder (the value of
/// the row's artifact column).
Result<std::string> WritePicture(WorkerContext& context, const std::string& stem, const RgbImage& image);

}  // namespace perceptbench::experiments::kit
