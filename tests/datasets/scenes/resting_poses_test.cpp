#include "datasets/scenes/resting_poses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "datasets/core/rng.h"
#include "datasets/scenes/placement_internal.h"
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

/// Solid angle of a u x v rectangle seen from distance d along its normal through its centre.
double RectangleSolidAngle(double u, double v, double d) {
  return 4.0 * std::asin(u * v / std::sqrt((u * u + 4 * d * d) * (v * v + 4 * d * d)));
}

TEST(RestingPosesTest, BoxQuasiStaticProbabilitiesAreTheFacesSolidAngles) {
  const double sx = 0.1, sy = 0.2, sz = 0.3;
  const CadModel box = ModelFromMesh("box", procedural::MakeBox(sx, sy, sz));
  const auto poses = ComputeStableRestingPoses(box);
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  ASSERT_EQ(poses->size(), 6u);
  double total = 0.0;
  for (const auto& p : *poses) {
    const Eigen::Vector3d n = p.face_normal_obj.cwiseAbs();
    double expected = 0.0;
    if (n.x() > 0.99) expected = RectangleSolidAngle(sy, sz, sx / 2);
    if (n.y() > 0.99) expected = RectangleSolidAngle(sx, sz, sy / 2);
    if (n.z() > 0.99) expected = RectangleSolidAngle(sx, sy, sz / 2);
    EXPECT_NEAR(p.quasi_static_probability, expected / (4.0 * 3.14159265358979323846), 1e-6) << n.transpose();
    total += p.quasi_static_probability;
  }
  EXPECT_NEAR(total, 1.0, 1e-6);
  // The largest faces (0.2 x 0.3) are likelier than by area: 0.3225 each vs 0.06 / 0.22 = 0.2727.
  EXPECT_GT((*poses)[0].quasi_static_probability, 0.06 / 0.22);
}

TEST(RestingPosesTest, UnstableFacesRollOntoStableOnes) {
  // The sheared prism above: its top and bottom are unstable; their solid angle rolls onto the sides.
  Mesh m = procedural::MakeBox(0.1, 0.1, 0.1);
  for (auto& v : m.vertices) v.x() += 3.0f * v.z();
  const auto poses = ComputeStableRestingPoses(ModelFromMesh("sheared", m));
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  ASSERT_EQ(poses->size(), 4u);
  double total = 0.0;
  for (const auto& p : *poses) total += p.quasi_static_probability;
  EXPECT_NEAR(total, 1.0, 1e-6);
}

TEST(RestingPosesTest, ScenesDrawPosesByTheChosenWeighting) {
  const CadModel box = ModelFromMesh("box", procedural::MakeBox(0.1, 0.2, 0.3));
  RestingPoseOptions options;
  options.weighting = RestingPoseWeighting::kQuasiStatic;
  const auto prepared = scenes_internal::PrepareModels({box}, /*upright=*/false, options, "table");
  ASSERT_TRUE(prepared.ok()) << prepared.status().message();
  const auto& m = prepared->front();
  Rng rng(StreamSeed(3, "resting_poses", "draws"));
  const int draws = 20000;
  std::vector<int> counts(m.resting.size(), 0);
  for (int i = 0; i < draws; ++i) {
    const Eigen::Matrix3d R = scenes_internal::WithRandomYaw(scenes_internal::DrawRestingFace(m, rng), rng);
    const Eigen::Vector3d down_obj = R.transpose() * Eigen::Vector3d(0, 0, -1);
    for (size_t k = 0; k < m.resting.size(); ++k) {
      if (down_obj.dot(m.resting[k].face_normal_obj) > 0.999) ++counts[k];
    }
  }
  for (size_t k = 0; k < m.resting.size(); ++k) {
    const double p = m.resting[k].quasi_static_probability;
    const double sigma = std::sqrt(p * (1 - p) / draws);
    EXPECT_NEAR(static_cast<double>(counts[k]) / draws, p, 4 * sigma) << "face " << k;
  }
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
