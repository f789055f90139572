#include "renderers/sensors/laser_scan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "datasets/procedural/primitives.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

using test_support::kPi;

// A closed 4 m x 6 m x 3 m box around the origin: from the centre, the wall at angle a is
// min(2 / |cos a|, 3 / |sin a|) away.
RayCaster Room() {
  static const Mesh box = procedural::MakeBox(4.0, 6.0, 3.0);
  return RayCaster::Build({{&box, Pose::Identity()}}, {1}).value();
}

double TrueRange(double a) { return std::min(2.0 / std::abs(std::cos(a)), 3.0 / std::abs(std::sin(a))); }

TEST(LaserScanTest, HokuyoDefaultsGive1081BeamsOver270Degrees) {
  LaserScanParams p;
  EXPECT_EQ(LaserNumBeams(p), 1081);
  p.range_noise_sigma_m = 0.0;
  const LaserScan s = ScanLaser(Room(), Pose::Identity(), p, 1).value();
  ASSERT_EQ(s.ranges.size(), 1081u);
  EXPECT_NEAR(s.AngleOf(0), -135.0 * kPi / 180, 1e-12);
  EXPECT_NEAR(s.AngleOf(1080), 135.0 * kPi / 180, 1e-12);
  for (size_t i = 0; i < s.ranges.size(); ++i) EXPECT_NEAR(s.ranges[i], TrueRange(s.AngleOf(i)), 1e-5) << i;
}

TEST(LaserScanTest, TheSensorPoseTurnsTheBeams) {
  LaserScanParams p;
  p.range_noise_sigma_m = 0.0;
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // facing +y
  const LaserScan s = ScanLaser(Room(), T, p, 1).value();
  EXPECT_NEAR(s.ranges[540], 3.0, 1e-5);  // straight ahead: the far wall 3 m away
  EXPECT_NEAR(s.ranges[180], 2.0, 1e-5);  // -90 degrees: the +x wall
}

TEST(LaserScanTest, RangeNoiseHasTheStatedSigmaAndIsSeeded) {
  LaserScanParams p;
  p.range_noise_sigma_m = 0.05;
  const LaserScan a = ScanLaser(Room(), Pose::Identity(), p, 3).value();
  const LaserScan b = ScanLaser(Room(), Pose::Identity(), p, 3).value();
  const LaserScan c = ScanLaser(Room(), Pose::Identity(), p, 4).value();
  EXPECT_EQ(a.ranges, b.ranges);
  EXPECT_NE(a.ranges, c.ranges);
  double sum = 0, sq = 0;
  for (size_t i = 0; i < a.ranges.size(); ++i) {
    const double e = a.ranges[i] - TrueRange(a.AngleOf(i));
    sum += e, sq += e * e;
  }
  const double n = a.ranges.size();
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sq / n), 0.05, 0.005);
}

TEST(LaserScanTest, ReturnsOutsideTheRangeLimitsAreInfinite) {
  LaserScanParams p;
  p.range_noise_sigma_m = 0.0;
  p.range_max_m = 2.5;
  p.range_min_m = 2.05;
  const LaserScan s = ScanLaser(Room(), Pose::Identity(), p, 1).value();
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const double r = TrueRange(s.AngleOf(i));
    if (r > 2.5 || r < 2.05) {
      EXPECT_TRUE(std::isinf(s.ranges[i])) << i;
    } else {
      EXPECT_NEAR(s.ranges[i], r, 1e-5) << i;
    }
  }
  p.range_max_m = 0.05;
  EXPECT_EQ(ScanLaser(Room(), Pose::Identity(), p, 1).status().message().rfind("range_max_m:", 0), 0u);
}

}  // namespace
}  // namespace perceptbench
