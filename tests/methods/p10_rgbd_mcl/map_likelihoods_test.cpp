#include "methods/p10_rgbd_mcl/map_likelihoods.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench::p10 {
namespace {

// A 1 x 1 m square on z = 0 (two triangles).
PlanarPolygon UnitSquare() {
  const std::vector<Eigen::Vector3d> corners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  return PolygonOnPlane(corners, Eigen::Vector3d::UnitZ(), 0.0, 0);
}

TEST(P10SamplePolygons, RegularGridInsideTheHull) {
  const std::vector<Eigen::Vector3f> s = SamplePolygons({UnitSquare()}, 0.1);
  ASSERT_EQ(s.size(), 100u) << "10 x 10 cell centres";
  for (const Eigen::Vector3f& p : s) {
    EXPECT_NEAR(p.z(), 0.0f, 1e-6f);
    EXPECT_GT(p.x(), 0.0f);
    EXPECT_LT(p.x(), 1.0f);
  }
  EXPECT_EQ(SamplePolygons({UnitSquare()}, 5.0).size(), 1u) << "smaller than a cell: its centroid";
}

// Points on the square score Eq. 10 at d = 0 up to the grid's half-diagonal; a point 1 m above it
// scores at d ~ 1 m.
TEST(P10PointMap, NearestSampleDistance) {
  auto map = PointMapLikelihood::Create({UnitSquare()}, 0.02);
  ASSERT_TRUE(map.ok()) << map.status().message();
  EXPECT_EQ((*map)->size(), 2500u);
  const LikelihoodTerms terms{LikelihoodParams{}};
  Eigen::Matrix4Xf on(4, 1), above(4, 1);
  on << 0.5f, 0.5f, 0.0f, 1.0f;
  above << 0.5f, 0.5f, 1.0f, 1.0f;
  const Eigen::Vector3d identity(0, 0, 0);
  EXPECT_NEAR((*map)->LogLikelihood(on, identity, 0.0, terms), terms.LogP(0.0), 1e-4);
  EXPECT_NEAR((*map)->LogLikelihood(above, identity, 0.0, terms), terms.LogP(1.0), 1e-3);
  // The particle's pose moves the points: shifted 1 m up by floor_z, `above` lands 2 m above.
  EXPECT_NEAR((*map)->LogLikelihood(above, identity, 1.0, terms), terms.LogP(2.0), 1e-3);
  EXPECT_FALSE(PointMapLikelihood::Create({}, 0.1).ok());
}

TEST(P10GridIntrinsics, PixelCentresLineUp) {
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  const CameraIntrinsics g = GridIntrinsics(k, 16, 12);
  EXPECT_EQ(g.width, 16);
  EXPECT_EQ(g.height, 12);
  // Small pixel c's centre is large pixel (c + 0.5) * 40 - 0.5: the same ray.
  for (int c : {0, 7, 15}) {
    const double x_large = (c + 0.5) * 40.0 - 0.5;
    EXPECT_NEAR((c - g.cx) / g.fx, (x_large - k.cx) / k.fx, 1e-12);
  }
}

// The rendered likelihood of the room's exact depth: at the true pose the grid pixels differ by
// rasterisation only (Eq. 10 near d = 0), and it beats poses 0.3 m and 0.1 rad off.
TEST(P10Projective, TruePoseScoresBestOnExactDepth) {
  const testing::BoxRoom& room = testing::ConformanceRoom();
  auto projective = ProjectiveLikelihood::Create(testing::RoomPlanesMesh(room));
  ASSERT_TRUE(projective.ok()) << projective.status().message();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  const Eigen::Vector3d truth(2.0, 1.5, 0.3);
  const DepthImage depth = testing::RoomDepth(room, k, testing::BasePose(truth) * testing::BaseToCamera());
  const LikelihoodTerms terms{LikelihoodParams{}};
  size_t points = 0;
  auto log_p = (*projective)->LogLikelihoods(depth, k, testing::BaseToCamera().matrix(), 16, 12,
                                             {truth, truth + Eigen::Vector3d(0.3, 0, 0), truth + Eigen::Vector3d(0, 0, 0.1)},
                                             0.0, terms, &points);
  ASSERT_TRUE(log_p.ok()) << log_p.status().message();
  EXPECT_EQ(points, 192u) << "every grid pixel sees a wall, the floor or a box";
  // Within what 3 pixels at r_max would cost (the grid's pixel centres sit half a pixel of the 160 x
  // 120 image off the small render's: a pixel on a depth edge may land on the other side).
  EXPECT_NEAR((*log_p)[0], 192 * terms.LogP(0.0), 3 * (terms.LogP(0.0) - terms.LogP(terms.r_max)));
  EXPECT_GT((*log_p)[0], (*log_p)[1]);
  EXPECT_GT((*log_p)[0], (*log_p)[2]);
}

}  // namespace
}  // namespace perceptbench::p10
