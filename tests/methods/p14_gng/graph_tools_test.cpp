#include "methods/p14_gng/graph_tools.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace perceptbench::p14 {
namespace {

using Eigen::Vector2i;
using Eigen::Vector3f;
using Eigen::Vector3i;

TEST(CliqueTrianglesTest, CompleteGraphOnFourVerticesHasFourTriangles) {
  const std::vector<Vector2i> edges = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  const std::vector<Vector3i> t = CliqueTriangles(4, edges);
  const std::vector<Vector3i> expected = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  EXPECT_EQ(t, expected);
}

TEST(CliqueTrianglesTest, SquareWithOneDiagonalGivesTwoTrianglesAndIgnoresDuplicatesAndOrder) {
  // 0-1-2-3-0 with diagonal 1-3 (given reversed and twice), plus a pendant vertex 4 and a lone 5.
  const std::vector<Vector2i> edges = {{1, 0}, {1, 2}, {2, 3}, {3, 0}, {3, 1}, {1, 3}, {2, 4}};
  const std::vector<Vector3i> t = CliqueTriangles(6, edges);
  const std::vector<Vector3i> expected = {{0, 1, 3}, {1, 2, 3}};
  EXPECT_EQ(t, expected);
  EXPECT_TRUE(CliqueTriangles(3, {}).empty());
  EXPECT_TRUE(CliqueTriangles(3, {{0, 1}, {1, 2}}).empty());  // a path has no 3-clique
}

TEST(OrientTowardsTest, NormalsFaceTheViewpoint) {
  const std::vector<Vector3f> v = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  std::vector<Vector3i> t = {{0, 1, 2}, {0, 2, 1}};
  OrientTowards(v, Vector3f::Zero(), &t);
  for (const Vector3i& tri : t) {
    const Vector3f n = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]);
    EXPECT_LT(n.z(), 0.0f);  // towards the origin at z = 0
  }
}

TEST(MeanShortestPathLengthsTest, WeightedPathAndAnIsolatedVertex) {
  // 0 --1 m-- 1 --2 m-- 2 on the x axis; 3 alone.
  const std::vector<Vector3f> v = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {9, 9, 9}};
  const std::vector<float> m = MeanShortestPathLengths(v, {{0, 1}, {1, 2}});
  ASSERT_EQ(m.size(), 4u);
  EXPECT_FLOAT_EQ(m[0], (1.0f + 3.0f) / 2.0f);
  EXPECT_FLOAT_EQ(m[1], (1.0f + 2.0f) / 2.0f);
  EXPECT_FLOAT_EQ(m[2], (3.0f + 2.0f) / 2.0f);
  EXPECT_FLOAT_EQ(m[3], 0.0f);
}

TEST(MeanShortestPathLengthsTest, TakesTheShorterOfTwoRoutes) {
  // Unit square 0(0,0) 1(1,0) 2(1,1) 3(0,1) with edges 0-1, 1-2, 2-3, 3-0 and the diagonal 0-2.
  const std::vector<Vector3f> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<float> m = MeanShortestPathLengths(v, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}});
  const float diag = std::sqrt(2.0f);
  EXPECT_NEAR(m[0], (1.0f + diag + 1.0f) / 3.0f, 1e-6);
  EXPECT_NEAR(m[1], (1.0f + 1.0f + 2.0f) / 3.0f, 1e-6);  // 1 -> 3: two unit edges (2 < 1 + sqrt 2)
}

}  // namespace
}  // namespace perceptbench::p14
