#include "datasets/scenes/resting_poses.h"

#include <gtest/gtest.h>

#include "tests/datasets/scenes/scene_test_util.h"

namespace perceptbench {
namespace {

using testing::ModelFromMesh;

TEST(RestingPosesTest, BoxHasSixFacesLargestFirst) {
  const CadModel box = ModelFromMesh("box", procedural::MakeBox(0.1, 0.2, 0.3));
  const auto poses = ComputeStableRestingPoses(box);
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  ASSERT_EQ(poses->size(), 6u);
  EXPECT_NEAR((*poses)[0].face_area_m2, 0.06, 1e-7);  // float vertices
  EXPECT_NEAR((*poses)[1].face_area_m2, 0.06, 1e-7);
  EXPECT_NEAR((*poses)[5].face_area_m2, 0.02, 1e-7);
  // Lying on a 0.2 x 0.3 face: normal +-x, COM 0.05 above the table, 0.1 from the nearest edge.
  EXPECT_NEAR(std::abs((*poses)[0].face_normal_obj.x()), 1.0, 1e-9);
  EXPECT_NEAR((*poses)[0].com_height_m, 0.05, 1e-7);
  EXPECT_NEAR((*poses)[0].stability_margin_m, 0.1, 1e-7);
  for (const auto& p : *poses) {
    EXPECT_LT((p.R_support_obj * p.face_normal_obj - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
    EXPECT_NEAR(p.R_support_obj.determinant(), 1.0, 1e-9);
  }
}

TEST(RestingPosesTest, CylinderRestsOnCapsAndSideFacets) {
  const CadModel can = ModelFromMesh("can", procedural::MakeCylinder(0.04, 0.12, 24));
  const auto poses = ComputeStableRestingPoses(can);
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  EXPECT_EQ(poses->size(), 2u + 24u);
  // The caps are the largest faces (pi r^2 (approx) > side facet 2 r sin(pi/24) h).
  EXPECT_NEAR(std::abs((*poses)[0].face_normal_obj.z()), 1.0, 1e-6);
  EXPECT_NEAR((*poses)[0].com_height_m, 0.06, 1e-6);
}

TEST(RestingPosesTest, ShearedPrismCannotStandOnItsBase) {
  // Shear x += 3 z: the top and bottom faces are displaced by -+0.15 m while the COM stays at the
  // origin, outside both; only the four side faces are stable.
  Mesh m = procedural::MakeBox(0.1, 0.1, 0.1);
  for (auto& v : m.vertices) v.x() += 3.0f * v.z();
  const auto poses = ComputeStableRestingPoses(ModelFromMesh("sheared", m));
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  for (const auto& p : *poses) EXPECT_LT(std::abs(p.face_normal_obj.z()), 0.99) << p.face_normal_obj.transpose();
  EXPECT_EQ(poses->size(), 4u);
  // A required margin removes faces whose COM projection is too close to an edge.
  RestingPoseOptions strict;
  strict.min_stability_margin_m = 1.0;
  EXPECT_FALSE(ComputeStableRestingPoses(ModelFromMesh("sheared", m), strict).ok());
}

TEST(RestingPosesTest, OffCentreMassShrinksTheMargin) {
  const CadModel box = ModelFromMesh("box", procedural::MakeBox(0.1, 0.1, 0.1), Eigen::Vector3f(0.04f, 0, 0));
  const auto poses = ComputeStableRestingPoses(box);
  ASSERT_TRUE(poses.ok());
  ASSERT_EQ(poses->size(), 6u);
  double min_margin = 1;
  for (const auto& p : *poses) min_margin = std::min(min_margin, p.stability_margin_m);
  EXPECT_NEAR(min_margin, 0.01, 1e-6);  // on the +-y/+-z faces the COM is 1 cm from the +x edge
}

TEST(RestingPosesTest, DegenerateMeshesAreErrors) {
  const auto flat = ComputeStableRestingPoses(ModelFromMesh("patch", procedural::MakePlane(0.2, 0.2)));
  ASSERT_FALSE(flat.ok());
  EXPECT_NE(flat.status().message().find("patch"), std::string::npos) << flat.status().message();
  CadModel none;
  none.id = "none";
  EXPECT_FALSE(ComputeStableRestingPoses(none).ok());
}

}  // namespace
}  // namespace perceptbench
