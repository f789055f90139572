// p10 map sizes and plane errors (methods/p10_rgbd_mcl/map_size.h): the planar encoding's bytes on
// hand polygons, an OctoMap of one scanned wall holds the wall's cells, and extracted planes match
// their true plane or none.
#include "methods/p10_rgbd_mcl/map_size.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::p10 {
namespace {

// A w x h rectangle in the plane x = x0 (normal -x, towards a viewer at the origin).
PlanarPolygon WallAtX(double x0, double w, double h) {
  std::vector<Eigen::Vector3d> corners;
  for (double y : {-w / 2, w / 2}) {
    for (double z : {0.0, h}) corners.emplace_back(x0, y, z);
  }
  return PolygonOnPlane(corners, -Eigen::Vector3d::UnitX(), -x0, 0);
}

TEST(P10MapSize, PlanarBytesFollowTheEncoding) {
  const std::vector<PlanarPolygon> map = {WallAtX(2.0, 2.0, 2.5), WallAtX(4.0, 1.0, 1.0)};
  ASSERT_EQ(map[0].hull.size(), 4u);
  EXPECT_EQ(PlanarMapBytes(map), 2 * (16 + 3 + 2) + 8 * (map[0].hull.size() + map[1].hull.size()));
  EXPECT_EQ(PlanarMapBytes({}), 0u);
}

TEST(P10MapSize, OctoMapOfAScannedWallHoldsItsCells) {
  // A 2 x 2 m wall in the middle of the 5 cm cells of x in [2.00, 2.05), sampled every 1 cm, seen
  // from the origin: 40 x 40 occupied cells, the free space in front of it.
  std::vector<Eigen::Vector3f> scan;
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 200; ++j) scan.emplace_back(2.025f, -1.0f + 0.01f * (i + 0.5f), 0.01f * (j + 0.5f));
  }
  const OctoMapSize size = OctoMapOfScans({scan}, {Eigen::Vector3d::Zero()}, 0.05, 10.0);
  EXPECT_EQ(size.occupied_leaves, 40u * 40u);
  EXPECT_GT(size.leaves, size.occupied_leaves) << "free cells along the beams";
  EXPECT_GT(size.bytes, 40u * 40u / 8) << "at least a bit per occupied cell";
  const OctoMapSize none = OctoMapOfScans({}, {}, 0.05, 10.0);
  EXPECT_EQ(none.occupied_leaves, 0u);
}

TEST(P10MapSize, PlanesMatchTheirTruePlaneOrNone) {
  const std::vector<PlanarPolygon> truth = {WallAtX(2.0, 2.0, 2.5), WallAtX(2.5, 2.0, 2.5)};
  PlanarPolygon tilted = WallAtX(2.03, 1.0, 1.0);  // 3 cm behind the first wall, turned by 2 deg
  const double a = 2.0 * M_PI / 180.0;
  tilted.normal = Eigen::Vector3d(-std::cos(a), std::sin(a), 0.0);
  const PlanarPolygon far = WallAtX(3.5, 1.0, 1.0);
  PlanarPolygon table = WallAtX(2.0, 1.0, 1.0);
  table.normal = Eigen::Vector3d::UnitZ();  // horizontal: no wall matches
  const std::vector<PlaneMatch> m = MatchPlanes({tilted, far, table}, truth, 10.0, 0.15);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].truth, 0);
  EXPECT_NEAR(m[0].angle_deg, 2.0, 1e-9);
  EXPECT_NEAR(m[0].distance_m, 0.03, 1e-9);
  EXPECT_EQ(m[1].truth, -1) << "1 m behind the second wall";
  EXPECT_EQ(m[2].truth, -1);
}

}  // namespace
}  // namespace perceptbench::p10
