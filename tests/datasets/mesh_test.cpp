#include "datasets/mesh.h"

#include <gtest/gtest.h>

#include <limits>

#include "datasets/procedural/primitives.h"

namespace perceptbench {
namespace {

TEST(MeshTest, ValidateNamesTheBrokenInvariant) {
  Mesh m = procedural::MakeBox(1, 1, 1);
  EXPECT_TRUE(m.Validate().ok());
  Mesh bad_index = m;
  bad_index.triangles[3] = Eigen::Vector3i(0, 1, 99);
  EXPECT_EQ(bad_index.Validate().message(), "triangle 3 has vertex index 99 outside [0, 24)");
  Mesh nan = m;
  nan.vertices[5].x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(nan.Validate().message(), "vertex 5 is not finite");
  Mesh colors = m;
  colors.colors.resize(3);
  EXPECT_EQ(colors.Validate().message(), "colors has 3 entries for 24 vertices");
  EXPECT_EQ(Mesh().Validate().message(), "mesh has no vertices");
}

TEST(MeshTest, AppendOffsetsIndicesAndKeepsSharedAttributes) {
  Mesh a = procedural::MakeBox(1, 1, 1);
  const Mesh b = procedural::MakePlane(1, 1);
  a.Append(b);
  EXPECT_EQ(a.vertices.size(), 28u);
  EXPECT_EQ(a.triangles.back(), Eigen::Vector3i(24, 26, 27));
  EXPECT_EQ(a.normals.size(), 28u);
  EXPECT_TRUE(a.colors.empty());
  EXPECT_TRUE(a.Validate().ok());
}

TEST(MeshTest, ComputeVertexNormalsPointsOutward) {
  Mesh s = procedural::MakeIcosphere(1.0, 2);
  s.normals.clear();
  s.ComputeVertexNormals();
  for (size_t i = 0; i < s.vertices.size(); ++i) EXPECT_GT(s.normals[i].dot(s.vertices[i]), 0.99f);
}

}  // namespace
}  // namespace perceptbench
