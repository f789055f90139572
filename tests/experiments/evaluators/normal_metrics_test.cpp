// normal_metrics.h: pixel classes of a two-plane truth (a crease down the middle) and the scores of
// a hand-made estimate.
#include "experiments/evaluators/normal_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 40 x 30: normal -z left of column 20, turned 10 degrees about y from column 20 on.
std::vector<Eigen::Vector3f> Crease() {
  std::vector<Eigen::Vector3f> n(40 * 30);
  const float a = float(10 * kPi / 180);
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 40; ++u) n[v * 40 + u] = u < 20 ? Eigen::Vector3f(0, 0, -1) : Eigen::Vector3f(std::sin(a), 0, -std::cos(a));
  }
  return n;
}

TEST(NormalMetrics, ClassesSplitBorderCreaseAndPlane) {
  NormalClassParams p;
  p.planar_radius_px = 3;
  p.border_px = 2;
  std::vector<Eigen::Vector3f> truth = Crease();
  truth[15 * 40 + 10].setConstant(NAN);  // a hole: no truth there, and ignored by its neighbours
  const auto c = ClassifyNormalPixels(truth, 40, 30, p);
  EXPECT_EQ(c[0], NormalPixelClass::kBorder);
  EXPECT_EQ(c[15 * 40 + 1], NormalPixelClass::kBorder);
  EXPECT_EQ(c[15 * 40 + 10], NormalPixelClass::kNoTruth);
  EXPECT_EQ(c[15 * 40 + 11], NormalPixelClass::kPlanar);
  for (int u = 17; u <= 22; ++u) EXPECT_EQ(c[15 * 40 + u], NormalPixelClass::kEdge) << u;  // within 3 px of the crease
  EXPECT_EQ(c[15 * 40 + 16], NormalPixelClass::kPlanar);
  EXPECT_EQ(c[15 * 40 + 23], NormalPixelClass::kPlanar);
}

TEST(NormalMetrics, ScoresCountErrorsPerClass) {
  NormalClassParams p;
  p.planar_radius_px = 3;
  p.border_px = 2;
  const std::vector<Eigen::Vector3f> truth = Crease();
  const auto c = ClassifyNormalPixels(truth, 40, 30, p);
  // The estimate: -z everywhere (right of the crease 10 degrees off), none at one planar pixel.
  std::vector<Eigen::Vector3f> estimate(truth.size(), Eigen::Vector3f(0, 0, -1));
  estimate[15 * 40 + 11].setConstant(NAN);
  const auto s = ScoreNormals(estimate, truth, c, 5.0);
  const NormalErrorSums& planar = s[size_t(NormalPixelClass::kPlanar)];
  EXPECT_EQ(planar.estimated, planar.pixels - 1);
  // Planar pixels right of the crease: columns 23..37, rows 2..27 (16 x 26 would be 15 x 26).
  const int64_t right = 15 * 26;
  EXPECT_EQ(planar.within, planar.estimated - right);
  EXPECT_NEAR(planar.error_deg, 10.0 * right, 1e-2 * right);
  const NormalErrorSums& edge = s[size_t(NormalPixelClass::kEdge)];
  EXPECT_EQ(edge.pixels, 6 * 26);
  EXPECT_EQ(edge.within, 3 * 26);
}

}  // namespace
}  // namespace perceptbench
