// The drawing helpers of kit/overlay_picture.h on planted images: outlines inside the region only, tints
// blended by alpha, depth shaded near-light / far-dark, thumbnails averaged down, thumbnail paths.
#include "experiments/families/kit/overlay_picture.h"

#include <gtest/gtest.h>

namespace perceptbench::experiments::kit {
namespace {

/// A 20 x 10 label image with region 7 = the square [5, 15) x [2, 8) (10 x 6 pixels).
MaskImage PlantedSquare() {
  MaskImage labels(20, 10, 1, 0);
  for (int v = 2; v < 8; ++v) {
    for (int u = 5; u < 15; ++u) labels.at(u, v) = 7;
  }
  return labels;
}

TEST(OverlayPictureTest, OutlineIsTheRegionsBorderBandAndNothingElse) {
  const MaskImage labels = PlantedSquare();
  RgbImage image(20, 10, 3, 100);
  EXPECT_EQ(OutlineRegion(labels, 7, kWrongColour, 1, &image), 10 * 6 - 8 * 4);
  EXPECT_EQ(PixelAt(image, 5, 2), kWrongColour);       // corner
  EXPECT_EQ(PixelAt(image, 10, 7), kWrongColour);      // bottom edge
  EXPECT_EQ(PixelAt(image, 10, 5), (Rgb{100, 100, 100}));  // interior
  EXPECT_EQ(PixelAt(image, 4, 2), (Rgb{100, 100, 100}));   // outside
  EXPECT_EQ(OutlineRegion(labels, 3, kWrongColour, 1, &image), 0);  // no such region
  RgbImage thick(20, 10, 3, 100);
  EXPECT_EQ(OutlineRegion(labels, 7, kCorrectColour, 2, &thick), 10 * 6 - 6 * 2);
}

TEST(OverlayPictureTest, TintBlendsTheRegionOnly) {
  const MaskImage labels = PlantedSquare();
  RgbImage image(20, 10, 3, 100);
  TintRegion(labels, 7, Rgb{0, 200, 0}, 0.5, &image);
  EXPECT_EQ(PixelAt(image, 10, 5), (Rgb{50, 150, 50}));
  EXPECT_EQ(PixelAt(image, 0, 0), (Rgb{100, 100, 100}));
}

TEST(OverlayPictureTest, DepthIsShadedNearLightFarDarkNoReturnBlack) {
  DepthImage depth(3, 1, 1, 0.0f);
  depth.at(0, 0) = 1.0f;
  depth.at(1, 0) = 2.0f;
  const RgbImage shaded = ScenePicture(RgbImage(), depth);
  ASSERT_EQ(shaded.width, 3);
  EXPECT_EQ(PixelAt(shaded, 0, 0), (Rgb{230, 230, 230}));
  EXPECT_EQ(PixelAt(shaded, 1, 0), (Rgb{60, 60, 60}));
  EXPECT_EQ(PixelAt(shaded, 2, 0), (Rgb{0, 0, 0}));
  const RgbImage rgb(3, 1, 3, 9);
  EXPECT_EQ(ScenePicture(rgb, depth).data, rgb.data);  // RGB when there is one
}

TEST(OverlayPictureTest, DownscaleAveragesAndKeepsTheAspect) {
  RgbImage image(4, 2, 3, 0);
  for (int v = 0; v < 2; ++v) {
    image.at(0, v, 0) = 200;  // left column bright red
    image.at(1, v, 0) = 100;
  }
  const RgbImage half = Downscale(image, 2);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 1);
  EXPECT_EQ(PixelAt(half, 0, 0), (Rgb{150, 0, 0}));
  EXPECT_EQ(PixelAt(half, 1, 0), (Rgb{0, 0, 0}));
  EXPECT_EQ(Downscale(image, 10).width, 4);  // already narrow enough
}

TEST(OverlayPictureTest, ThumbnailSitsBesideItsPicture) {
  EXPECT_EQ(ThumbnailPath("artifacts/scene=01-ab/vfh.png"), "artifacts/scene=01-ab/vfh.thumb.png");
  EXPECT_EQ(ThumbnailPath("artifacts/x/picture"), "artifacts/x/picture.thumb.png");
}

}  // namespace
}  // namespace perceptbench::experiments::kit
