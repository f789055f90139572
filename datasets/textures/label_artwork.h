// Seeded procedural label artwork for product textures (issue 15): the printed surfaces of boxes,
// cans and bottles that local-feature methods (SIFT, ORB, AKAZE; papers p02, p07, p08) match on, and
// a texture-minimal style (uniform colours, few edges) for edge-based recognition of texture-poor
// objects (paper p04). OpenCV draws the artwork and stays in the .cpp.
//
// Image convention: row-major RgbImage, row 0 at the top, "up" in the artwork = towards row 0.
// Values are the 8-bit albedo the renderer reads directly (renderers/osmesa: texture byte / 255 is
// the albedo; no sRGB decoding).
#pragma once

#include <array>
#include <cstdint>
#include <utility>

#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench::textures {

enum class ArtworkStyle {
  kRich,     // colour blocks, photo-like noise, logo shapes, text in OpenCV's Hershey fonts, a barcode
  kMinimal,  // a uniform base colour with at most two large uniform blocks: few, straight edges
  kDense,    // kRich plus small print (an ingredients panel, a nutrition table) and a second logo: ~320
             // SIFT features a framed 640 x 480 product photo (kRich ~106; paper p07's Semantic3D ~382)
};

/// The names of ArtworkStyle in experiment files and JSON (params codec).
inline std::array<std::pair<ArtworkStyle, const char*>, 3> EnumNames(ArtworkStyle) {
  return {{{ArtworkStyle::kRich, "rich"}, {ArtworkStyle::kMinimal, "minimal"}, {ArtworkStyle::kDense, "dense"}}};
}

/// Artwork of `width` x `height` pixels (each in [8, 8192], checked: InvalidInput naming the size),
/// a pure function of (style, size, seed): the same arguments give the same bytes, another seed
/// another design (other colours, words, shapes and layout).
Result<RgbImage> MakeLabelArtwork(ArtworkStyle style, int width, int height, uint64_t seed);

/// MakeLabelArtwork(style, width, height, seed) with a flavour panel painted over it when flavour_seed
/// != 0 (paper p07 Fig. 7: juices of one make share logo and top and differ in a small text and a
/// drawing): a panel of a third of the width and a fifth of the height in the lower middle, holding a
/// drawing and a word drawn from flavour_seed. Outside the panel the bytes are MakeLabelArtwork's.
Result<RgbImage> MakeFlavouredArtwork(ArtworkStyle style, int width, int height, uint64_t seed, uint64_t flavour_seed);

/// Fraction of pixels on an edge (OpenCV Canny, hysteresis thresholds 50 / 150 on the grey image):
/// the measure that separates the styles (a rich label is ~5-20% edges, a minimal one < 1%).
double EdgePixelFraction(const RgbImage& image);

}  // namespace perceptbench::textures
