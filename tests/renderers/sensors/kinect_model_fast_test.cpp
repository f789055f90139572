#include "renderers/sensors/kinect_model_fast.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace perceptbench {
namespace {

// The fast engine's acos (Abramowitz & Stegun 4.4.46) against std::acos on 10^6 + 1 points of [0, 1]:
// within 2.2e-8 rad (the truncated constant term: pi/2 - 1.5707963050 = 2.18e-8 at c = 0; A & S state
// 2e-8), and exact at c = 1.
TEST(KinectModelFastTest, AcosPolynomialIsWithinItsBound) {
  double worst = 0.0, at = 0.0;
  constexpr int kSteps = 1000000;
  for (int i = 0; i <= kSteps; ++i) {
    const double c = double(i) / kSteps;
    const double err = std::abs(kinect_fast::AcosPolynomial(c) - std::acos(c));
    if (err > worst) worst = err, at = c;
  }
  EXPECT_LE(worst, 2.2e-8);
  EXPECT_EQ(kinect_fast::AcosPolynomial(1.0), 0.0);
  std::printf("[ measured ] AcosPolynomial max error %.3g rad at c = %.6f\n", worst, at);
}

}  // namespace
}  // namespace perceptbench
