// Mode A's ROI geometry (experiments/families/p07_odufinder/p07_roi_geometry.h): the drawn extrinsic
// error has exactly the asked magnitudes and is seeded.
#include "experiments/families/p07_odufinder/p07_roi_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::experiments::p07 {
namespace {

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
