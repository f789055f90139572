#include "methods/p01_cvfh/affordances/stable_planes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "datasets/procedural/cad_library.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::p01 {
namespace {

CadModel Primitive(const std::string& id, Mesh mesh) {
  CadModel m;
  m.id = id;
  m.category = id;
  m.mesh = std::make_shared<Mesh>(std::move(mesh));
  m.center_of_mass = Eigen::Vector3f::Zero();  // primitives are centred at the origin
  return m;
}

int CountPlanes(const CadModel& model, StablePlaneSet* set_out = nullptr) {
  auto set = ComputeStablePlanes(model);
  EXPECT_TRUE(set.ok()) << set.status().message();
  if (!set.ok()) return -1;
  if (set_out) *set_out = *set;
  return static_cast<int>(set->planes.size());
}

bool HasPlaneNear(const StablePlaneSet& set, const Eigen::Vector3d& n, double deg) {
  for (const auto& p : set.planes) {
    for (const auto& e : p.equivalent_normals_obj) {
      if (std::acos(std::clamp(e.dot(n), -1.0, 1.0)) * 180 / M_PI <= deg) return true;
    }
  }
  return false;
}

TEST(StablePlanesTest, CubeHasOneStablePlane) {
  StablePlaneSet set;
  EXPECT_EQ(CountPlanes(Primitive("cube", procedural::MakeBox(0.1, 0.1, 0.1)), &set), 1);
  EXPECT_EQ(set.candidate_faces, 6);
  EXPECT_EQ(set.stable_faces, 6);
  ASSERT_EQ(set.planes.size(), 1u);
  EXPECT_EQ(set.planes[0].equivalent_normals_obj.size(), 6u);  // all six faces are one pose
  EXPECT_NEAR(set.planes[0].com_height_m, 0.05, 1e-6);
  EXPECT_NEAR(set.planes[0].stability_margin_m, 0.05, 1e-6);
}

TEST(StablePlanesTest, CylinderHasTwoStablePlanes) {
  StablePlaneSet set;
  EXPECT_EQ(CountPlanes(Primitive("cyl", procedural::MakeCylinder(0.04, 0.15, 64)), &set), 2);
  EXPECT_GT(set.stable_faces, 10);  // caps + many side clusters before removing duplicates
  EXPECT_TRUE(HasPlaneNear(set, -Eigen::Vector3d::UnitZ(), 1.0));
  EXPECT_TRUE(HasPlaneNear(set, Eigen::Vector3d::UnitZ(), 1.0));
  EXPECT_TRUE(HasPlaneNear(set, Eigen::Vector3d::UnitX(), 6.0));
}

TEST(StablePlanesTest, RectangularBoxHasThree) {
  // Three distinct face pairs; opposite faces are duplicates.
  EXPECT_EQ(CountPlanes(Primitive("brick", procedural::MakeBox(0.2, 0.1, 0.05))), 3);
}

TEST(StablePlanesTest, SupportRotationPutsTheFaceDown) {
  StablePlaneSet set;
  CountPlanes(Primitive("brick", procedural::MakeBox(0.2, 0.1, 0.05)), &set);
  for (const auto& p : set.planes) {
    EXPECT_NEAR((p.R_support_obj * p.normal_obj - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(p.R_support_obj.determinant(), 1.0, 1e-9);
  }
}

TEST(StablePlanesTest, UnstableFaceIsRejected) {
  // A centre of mass just beyond the +x end (a weight glued on): the long faces tip over, the end
  // faces still stand.
  CadModel m = Primitive("offset_box", procedural::MakeBox(0.3, 0.05, 0.05));
  m.center_of_mass = Eigen::Vector3f(0.16f, 0.0f, 0.0f);
  auto set = ComputeStablePlanes(m);
  ASSERT_TRUE(set.ok()) << set.status().message();
  EXPECT_EQ(set->candidate_faces, 6);
  EXPECT_EQ(set->stable_faces, 2);
  m.center_of_mass = Eigen::Vector3f(0.5f, 0.5f, 0.5f);  // far outside: no stable face at all
  auto none = ComputeStablePlanes(m);
  EXPECT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("offset_box"), std::string::npos);
}

TEST(StablePlanesTest, BadInputNamesTheProblem) {
  CadModel empty;
  empty.id = "nothing";
  auto r = ComputeStablePlanes(empty);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("nothing"), std::string::npos);
  CadModel flat = Primitive("flat", procedural::MakePlane(0.1, 0.1));
  EXPECT_FALSE(ComputeStablePlanes(flat).ok());
  StablePlaneParams p;
  p.cluster_angle_deg = 50;
  auto bad = ComputeStablePlanes(Primitive("cube", procedural::MakeBox(0.1, 0.1, 0.1)), p);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("cluster_angle_deg"), std::string::npos);
}

// The paper's six objects (procedural stand-ins, nominal variant 0). Expected counts are what a
// plausible set looks like; the exact numbers are recorded here so a change is visible.
struct PaperObjectCase {
  const char* category;
  int min_planes, max_planes;
};

class PaperObjectsTest : public ::testing::TestWithParam<PaperObjectCase> {};

TEST_P(PaperObjectsTest, PlausibleSmallSet) {
  const auto& c = GetParam();
  auto model = procedural::MakeCadModel(c.category, 0, 1);
  ASSERT_TRUE(model.ok()) << model.status().message();
  StablePlaneSet set;
  const int n = CountPlanes(*model, &set);
  RecordProperty("stable_planes", n);
  std::cout << c.category << ": hull triangles " << set.hull_triangles << ", faces " << set.candidate_faces
            << ", stable " << set.stable_faces << ", distinct " << n << "\n";
  EXPECT_GE(n, c.min_planes);
  EXPECT_LE(n, c.max_planes);
  // Every object resting upright is one of its stable poses (the library's canonical pose).
  EXPECT_TRUE(HasPlaneNear(set, -Eigen::Vector3d::UnitZ(), 10.0)) << c.category;
}

INSTANTIATE_TEST_SUITE_P(P01, PaperObjectsTest,
                         ::testing::Values(PaperObjectCase{"cylinder", 2, 2}, PaperObjectCase{"ball", 1, 1},
                                           PaperObjectCase{"book", 3, 3}, PaperObjectCase{"open_box", 4, 4},
                                           PaperObjectCase{"mug", 5, 12}, PaperObjectCase{"bowl", 2, 3}),
                         [](const auto& info) { return std::string(info.param.category); });

}  // namespace
}  // namespace perceptbench::p01
