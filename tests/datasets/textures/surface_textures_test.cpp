#include "datasets/textures/surface_textures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace perceptbench::textures {
namespace {

// Mean absolute difference of two same-sized RGB images, per channel value.
double MeanAbsDiff(const RgbImage& a, const RgbImage& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.data.size(); ++i) sum += std::abs(int(a.data[i]) - int(b.data[i]));
  return sum / a.data.size();
}

// Mean absolute difference between column i and column i + 1 (rows with `vertical`), cyclically.
double MeanStep(const RgbImage& img, bool vertical, int i) {
  double sum = 0.0;
  const int len = vertical ? img.height : img.width, other = vertical ? img.width : img.height;
  for (int j = 0; j < other; ++j) {
    for (int c = 0; c < 3; ++c) {
      const int a = vertical ? img.at(j, i, c) : img.at(i, j, c);
      const int b = vertical ? img.at(j, (i + 1) % len, c) : img.at((i + 1) % len, j, c);
      sum += std::abs(a - b);
    }
  }
  return sum / (3.0 * other);
}

// Texels far (> 60 summed over the channels) from the top-left texel's colour.
int FarTexels(const RgbImage& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(int(img.at(x, y, c)) - int(img.at(0, 0, c)));
      n += d > 60;
    }
  }
  return n;
}

TEST(SurfaceTexturesTest, SameSeedSameBytesOtherSeedOtherDesign) {
  for (SurfaceMaterial m : {SurfaceMaterial::kPaint, SurfaceMaterial::kBrick, SurfaceMaterial::kWood,
                            SurfaceMaterial::kTiles, SurfaceMaterial::kPoster, SurfaceMaterial::kDoorSign}) {
    const RgbImage a = MakeSurfaceTexture(m, 240, 270, 100.0, 5, "f0_office_3").value();
    const RgbImage b = MakeSurfaceTexture(m, 240, 270, 100.0, 5, "f0_office_3").value();
    const RgbImage c = MakeSurfaceTexture(m, 240, 270, 100.0, 6, "f0_office_3").value();
    EXPECT_EQ(a.data, b.data) << int(m);
    EXPECT_GT(MeanAbsDiff(a, c), 1.0) << int(m);
  }
}

TEST(SurfaceTexturesTest, RepeatedDesignsTileSeamlessly) {
  // The step across the wrap (last column to first) is no larger than the largest interior step (a
  // grout or mortar edge): a pattern cut off mid-unit would add a seam edge beside a joint there.
  for (SurfaceMaterial m : {SurfaceMaterial::kPaint, SurfaceMaterial::kBrick, SurfaceMaterial::kWood,
                            SurfaceMaterial::kTiles}) {
    ASSERT_TRUE(IsRepeatedMaterial(m));
    const RgbImage t = MakeSurfaceTexture(m, 120, 120, 100.0, 9).value();
    for (bool vertical : {false, true}) {
      const int len = vertical ? t.height : t.width;
      double interior = 0.0;
      for (int i = 0; i + 1 < len; ++i) interior = std::max(interior, MeanStep(t, vertical, i));
      EXPECT_LE(MeanStep(t, vertical, len - 1), interior) << int(m) << " " << vertical;
    }
  }
  EXPECT_FALSE(IsRepeatedMaterial(SurfaceMaterial::kPoster));
  EXPECT_FALSE(IsRepeatedMaterial(SurfaceMaterial::kDoorSign));
}

TEST(SurfaceTexturesTest, BricksHaveTheirRealSize) {
  // 1.2 m at 100 texels/m: 0.075 m courses -> 16 courses of 7.5 texels; count mortar rows (rows that
  // are one colour across the image).
  const RgbImage t = MakeSurfaceTexture(SurfaceMaterial::kBrick, 120, 120, 100.0, 3).value();
  int mortar_rows = 0;
  for (int y = 0; y < t.height; ++y) {
    bool uniform = true;
    for (int x = 1; x < t.width && uniform; ++x) uniform = t.at(x, y, 0) == t.at(0, y, 0);
    mortar_rows += uniform;
  }
  EXPECT_EQ(mortar_rows, 16);  // one texel of 1 cm mortar per course
}

TEST(SurfaceTexturesTest, PanelsCarryMoreStructureThanPaint) {
  const RgbImage paint = MakeSurfaceTexture(SurfaceMaterial::kPaint, 300, 270, 100.0, 1).value();
  const RgbImage poster = MakeSurfaceTexture(SurfaceMaterial::kPoster, 300, 270, 100.0, 1).value();
  const RgbImage sign = MakeSurfaceTexture(SurfaceMaterial::kDoorSign, 300, 270, 100.0, 1, "f1_lab_9").value();
  EXPECT_EQ(FarTexels(paint), 0);
  EXPECT_GT(FarTexels(poster), 59 * 84 / 4);  // a quarter of the A1 poster's texels at least
  EXPECT_GT(FarTexels(sign), 0);
}

TEST(SurfaceTexturesTest, BadSizeIsAnError) {
  const Result<RgbImage> r = MakeSurfaceTexture(SurfaceMaterial::kPaint, 4, 100, 100.0, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("4x100"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace perceptbench::textures
