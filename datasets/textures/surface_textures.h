// Seeded procedural textures for the walls, floors and ceilings of buildings (issue 14, "Textures on
// walls and floors"): repeated patterns (paint, brick, wood, tiles) that tile seamlessly under
// GL_REPEAT, and unique panels (a painted wall face with a poster, or with a door sign naming its
// room) for distinctive places. Place recognition then meets both perceptual aliasing (one repeated
// pattern on many walls) and distinctive places (a panel that exists once). OpenCV draws them and
// stays in the .cpp.
//
// Image convention as label_artwork.h: row-major RgbImage, row 0 at the top ("up" on the surface),
// 8-bit albedo the renderer reads directly.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench::textures {

enum class SurfaceMaterial {
  kPaint,     // a uniform seeded colour with faint texel noise (tileable)
  kBrick,     // running-bond bricks with mortar joints, a colour jitter per brick (tileable)
  kWood,      // planks with grain streaks, a tone per plank (tileable)
  kTiles,     // square tiles with grout lines, a tone per tile (tileable)
  kPoster,    // unique: a paint background with a rich-artwork poster (label_artwork.h) on it
  kDoorSign,  // unique: a paint background with a plate carrying a text (a room name)
};
inline std::array<std::pair<SurfaceMaterial, const char*>, 6> EnumNames(SurfaceMaterial) {
  return {{{SurfaceMaterial::kPaint, "paint"},
           {SurfaceMaterial::kBrick, "brick"},
           {SurfaceMaterial::kWood, "wood"},
           {SurfaceMaterial::kTiles, "tiles"},
           {SurfaceMaterial::kPoster, "poster"},
           {SurfaceMaterial::kDoorSign, "door_sign"}}};
}

/// True for the materials that tile seamlessly (paint, brick, wood, tiles); false for the unique panels.
bool IsRepeatedMaterial(SurfaceMaterial material);

/// A `width` x `height` texel image (each in [8, 8192], else InvalidInput naming the size) of
/// `material` covering `width / texels_per_m` x `height / texels_per_m` metres of surface, so bricks,
/// planks and tiles keep their real size (brick 0.25 x 0.075 m, plank 0.15 m wide, tile 0.3 m:
/// common building dimensions, rounded so a whole number fits the image and repeats seamlessly).
/// `text` is the door sign's text (ignored by other materials). A pure function of the arguments.
Result<RgbImage> MakeSurfaceTexture(SurfaceMaterial material, int width, int height, double texels_per_m,
                                    uint64_t seed, const std::string& text = "");

}  // namespace perceptbench::textures
