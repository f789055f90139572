// Mode A's ROI geometry (experiments/families/p07_odufinder/p07_roi_geometry.h): box IoU on hand-counted
// boxes, and the drawn extrinsic error has exactly the asked magnitudes and is seeded.
#include "experiments/families/p07_odufinder/p07_roi_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::experiments::p07 {
namespace {

TEST(P07RoiGeometryTest, BoxIouOfHandCountedBoxes) {
  const PixelBox a{0, 0, 9, 9};    // 100 pixels
  const PixelBox b{5, 0, 14, 9};   // 100 pixels, 50 shared
  EXPECT_DOUBLE_EQ(BoxIou(a, b), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(BoxIou(a, a), 1.0);
  EXPECT_DOUBLE_EQ(BoxIou(a, PixelBox{10, 10, 12, 12}), 0.0);
  EXPECT_DOUBLE_EQ(BoxIou(PixelBox{}, PixelBox{}), 0.0);
  PixelBox grown;
  grown.Add(3, 4);
  grown.Add(1, 7);
  EXPECT_EQ(grown.Area(), 3.0 * 4.0);
}

TEST(P07RoiGeometryTest, ExtrinsicErrorHasTheAskedMagnitudes) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const Eigen::Isometry3d e = DrawExtrinsicError(2.0, 0.01, rng);
    EXPECT_NEAR(Eigen::AngleAxisd(e.linear()).angle() * 180.0 / M_PI, 2.0, 1e-9);
    EXPECT_NEAR(e.translation().norm(), 0.01, 1e-12);
    Rng again(seed);
    EXPECT_TRUE(e.isApprox(DrawExtrinsicError(2.0, 0.01, again))) << "seeded";
  }
  Rng a(1), b(2);
  EXPECT_FALSE(DrawExtrinsicError(2.0, 0.01, a).isApprox(DrawExtrinsicError(2.0, 0.01, b))) << "the axis is drawn";
}

}  // namespace
}  // namespace perceptbench::experiments::p07
