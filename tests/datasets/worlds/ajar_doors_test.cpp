// Door leaves ajar and bins (datasets/worlds/ajar_doors.h): a closed leaf fills its opening in the wall
// plane, an ajar one turns about its hinge jamb by the angle towards room_b, its faces' normals that
// far off the wall's; a bin stands on the floor with its normals all around the vertical; bad input.
#include "datasets/worlds/ajar_doors.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/datasets/worlds/world_test_util.h"

namespace perceptbench::worlds {
namespace {

constexpr double kDoorTestDegPerRad = 180.0 / 3.14159265358979323846;

// The largest |angle| between a world-frame mesh normal and the horizontal direction `d` (either
// sign) over the mesh's vertices whose normal is horizontal, and the smallest: degrees.
std::pair<double, double> HorizontalNormalSpread(const Mesh& m, const Pose& T, const Eigen::Vector2d& d) {
  double lo = 90.0, hi = 0.0;
  for (const Eigen::Vector3f& n_model : m.normals) {
    const Eigen::Vector3d n = T.linear() * n_model.cast<double>();
    if (std::abs(n.z()) > 1e-6) continue;
    const double a = std::acos(std::min(1.0, std::abs(n.head<2>().normalized().dot(d)))) * kDoorTestDegPerRad;
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return {lo, hi};
}

TEST(AjarDoorsTest, LeafTurnsAboutItsHingeByTheAngle) {
  for (const Building* b : {&testing::DefaultBuilding(), &testing::ShearedBuilding()}) {
    ASSERT_FALSE(b->doors.empty());
    for (int i : {0, int(b->doors.size()) - 1}) {
      const Door& d = b->doors[size_t(i)];
      const DoorLeaf closed = MakeDoorLeaf(*b, i, 0.0).value();
      EXPECT_LT((closed.T_world_leaf.translation().head<2>() - d.centre).norm(), 1e-9) << "closed: centred in the opening";
      EXPECT_NEAR(closed.T_world_leaf.translation().z(), b->FloorZ(d.floor) + d.height_m / 2, 1e-9);
      EXPECT_NEAR((closed.hinge - d.centre).norm(), d.width_m / 2, 1e-9);
      for (double ajar : {5.0, 30.0, 60.0}) {
        const DoorLeaf leaf = MakeDoorLeaf(*b, i, ajar).value();
        // The leaf's normal (its y axis) is `ajar` off the wall's normal.
        const Eigen::Vector2d leaf_normal = leaf.T_world_leaf.linear().col(1).head<2>();
        EXPECT_NEAR(std::acos(std::abs(leaf_normal.dot(d.normal.normalized()))) * kDoorTestDegPerRad, ajar, 1e-6);
        // The hinge stays put, the centre is half a width from it, on room_b's side of the wall.
        EXPECT_LT((leaf.hinge - closed.hinge).norm(), 1e-12);
        const Eigen::Vector2d c = leaf.T_world_leaf.translation().head<2>();
        EXPECT_NEAR((c - leaf.hinge).norm(), d.width_m / 2, 1e-9);
        EXPECT_GT((c - d.centre).dot(d.normal), 0.0) << "swings towards room_b";
        // Its mesh's faces carry that turn: the wide faces `ajar` off the wall normal, the narrow ones
        // 90 - ajar.
        const auto [lo, hi] = HorizontalNormalSpread(DoorLeafMesh(leaf), leaf.T_world_leaf, d.normal.normalized());
        EXPECT_NEAR(lo, std::min(ajar, 90.0 - ajar), 1e-4);
        EXPECT_NEAR(hi, std::max(ajar, 90.0 - ajar), 1e-4);
      }
    }
  }
}

TEST(AjarDoorsTest, BinStandsOnTheFloorWithNormalsAllAround) {
  const Building& b = testing::DefaultBuilding();
  const Bin bin = MakeBin(b, 1, b.rooms.back().centre, 0.2, 0.6).value();
  EXPECT_NEAR(bin.T_world_bin.translation().z(), b.FloorZ(1) + 0.3, 1e-12);
  const Mesh m = BinMesh(bin);
  ASSERT_FALSE(m.normals.empty());
  // 64 segments: some side normal within 3 degrees of every horizontal direction.
  for (double deg = 0; deg < 180; deg += 7.5) {
    const Eigen::Vector2d d(std::cos(deg / kDoorTestDegPerRad), std::sin(deg / kDoorTestDegPerRad));
    EXPECT_LT(HorizontalNormalSpread(m, bin.T_world_bin, d).first, 3.0) << deg;
  }
  float zmin = 1e9f;
  for (const auto& v : m.vertices) zmin = std::min(zmin, v.z());
  EXPECT_NEAR(bin.T_world_bin.translation().z() + zmin, b.FloorZ(1), 1e-6) << "its bottom on the floor";
}

TEST(AjarDoorsTest, BadInputIsNamed) {
  const Building& b = testing::DefaultBuilding();
  EXPECT_NE(MakeDoorLeaf(b, -1, 10).status().message().find("door:"), std::string::npos);
  EXPECT_NE(MakeDoorLeaf(b, int(b.doors.size()), 10).status().message().find("door:"), std::string::npos);
  EXPECT_NE(MakeDoorLeaf(b, 0, 91).status().message().find("ajar_deg"), std::string::npos);
  EXPECT_NE(MakeBin(b, 0, {0, 0}, 0.0, 1.0).status().message().find("radius_m"), std::string::npos);
  EXPECT_NE(MakeBin(b, 0, {0, 0}, 0.2, -1.0).status().message().find("height_m"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::worlds
