#include "methods/p10_rgbd_mcl/likelihood.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::p10 {
namespace {

// Hand values of Eq. 10 (computed with Python's math.erfc): beta 0.01, sigma_r^2 = 0.5 m^2 (sigma
// 0.7071 m), r_max 3 m: c_r = 1 / (Phi(3 / 0.7071) - 0.5) = 2.0000441819699986.
TEST(P10Likelihood, Eq10OnHandValues) {
  const LikelihoodParams p;
  EXPECT_NEAR(TruncationConstant(p), 2.0000441819699986, 1e-12);
  EXPECT_NEAR(PointLikelihood(0.0, p), 0.34128404094102766, 1e-12);
  EXPECT_NEAR(PointLikelihood(1.0, p), 0.33415116667554096, 1e-12);
  EXPECT_NEAR(PointLikelihood(3.0, p), 0.33000139256128186, 1e-12);
  EXPECT_NEAR(PointLikelihood(5.0, p), 0.33000139256128186, 1e-12) << "d clipped at r_max";
  LikelihoodParams sd = p;
  sd.sigma_reading = SigmaReading::kStdDev;  // sigma_r = 0.5 m
  EXPECT_NEAR(PointLikelihood(0.0, sd), 0.34595769124754466, 1e-12);
  const LikelihoodTerms terms(p);
  EXPECT_NEAR(std::exp(terms.LogP(1.0)), PointLikelihood(1.0, p), 1e-12);
}

// Eq. 11 is the sum of the per-point logs at Eq. 9's minimum distance; the vectorised form agrees.
TEST(P10Likelihood, Eq11SumsLogsAtTheNearestPlane) {
  std::vector<PlanarPolygon> planes(2);
  planes[0].normal = Eigen::Vector3d::UnitX();
  planes[0].offset = 2.0;  // x = 2
  planes[1].normal = Eigen::Vector3d::UnitY();
  planes[1].offset = -1.0;  // y = -1
  Eigen::Matrix3Xf pts(3, 3);
  pts.col(0) << 1.5f, 0.0f, 0.3f;   // 0.5 to x = 2, 1.0 to y = -1
  pts.col(1) << 2.0f, 2.0f, 0.0f;   // on x = 2
  pts.col(2) << -4.0f, 5.0f, 0.0f;  // 6 and 6: clipped at 3
  const LikelihoodParams p;
  const double expected = std::log(PointLikelihood(0.5, p)) + std::log(PointLikelihood(0.0, p)) +
                          std::log(PointLikelihood(3.0, p));
  EXPECT_NEAR(LogLikelihood(pts, planes, {0, 1}, p), expected, 1e-6);
  EXPECT_NEAR(LogLikelihood(pts, planes, {}, p), 3 * std::log(PointLikelihood(3.0, p)), 1e-9) << "no plane";
  // The same points as level-frame points of a particle at (1, -1, 90 degrees), floor at z = 0.5.
  const Eigen::Vector3d pose(1.0, -1.0, 1.5707963267948966);
  Eigen::Matrix4Xf level(4, 3);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3f w = pts.col(i);
    level.col(i) << (w.y() + 1.0f), -(w.x() - 1.0f), w.z() - 0.5f, 1.0f;  // R(-90) (w - t)
  }
  EXPECT_NEAR(LogLikelihoodInfinite(level, pose, 0.5, PlaneRowsOf(planes, {0, 1}), LikelihoodTerms(p)), expected, 1e-5);
}

// The bounded reading of Eq. 9: beyond the polygon's edge the distance runs to that edge.
TEST(P10Likelihood, PolygonDistanceRunsToTheEdge) {
  const std::vector<Eigen::Vector3d> corners = {{2, 0, 0}, {2, 1, 0}, {2, 1, 1}, {2, 0, 1}};
  const PlanarPolygon wall = PolygonOnPlane(corners, Eigen::Vector3d::UnitX(), 2.0, 0);
  Eigen::Matrix3Xf pts(3, 2);
  pts.col(0) << 1.5f, 2.0f, 0.5f;  // 0.5 in front of the plane, 1 m beside the polygon
  pts.col(1) << 1.5f, 0.5f, 0.5f;  // in front of the polygon
  LikelihoodParams p;
  p.distance = DistanceKind::kPolygon;
  EXPECT_NEAR(PolygonDistance(wall, pts.col(0).cast<double>()), std::sqrt(1.25), 1e-9);
  EXPECT_NEAR(LogLikelihood(pts, {wall}, {0}, p),
              std::log(PointLikelihood(std::sqrt(1.25), p)) + std::log(PointLikelihood(0.5, p)), 1e-6);
  p.distance = DistanceKind::kInfinitePlane;
  EXPECT_NEAR(LogLikelihood(pts, {wall}, {0}, p), 2 * std::log(PointLikelihood(0.5, p)), 1e-6);
}

TEST(P10Likelihood, ValidateNamesTheBadField) {
  LikelihoodParams p;
  p.beta = 1.5;
  EXPECT_NE(p.Validate().message().find("beta"), std::string::npos);
  p = LikelihoodParams();
  p.sigma_r2 = 0.0;
  EXPECT_NE(p.Validate().message().find("sigma_r2"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::p10
