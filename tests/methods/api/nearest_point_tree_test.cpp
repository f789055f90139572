// NearestPointTree returns the exact nearest point: the brute-force minimum of the squared distance
// summed x, y, z in float (FLANN's L2_Simple order), on a surface with near and far queries, duplicated
// points and clouds smaller than one leaf; and the very row and distance FLANN's KDTreeSingleIndex
// (15 per leaf, as pcl::KdTreeFLANN) returns, ties included; NearestBelow, bounded just above any
// row's distance, returns that same row, and nothing when bounded at the nearest distance;
// NearestTwoBelow returns the same row and the brute-force distance of the second-nearest.
#include "methods/api/nearest_point_tree.h"

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

namespace perceptbench {
namespace {

float SquaredDistanceXyzOrder(const float* a, const float* b) {
  const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  float d = dx * dx;
  d += dy * dy;
  d += dz * dz;
  return d;
}

// Checks `queries` (n x 3) against brute force over `xyz` and against FLANN's row choice.
void ExpectExact(const std::vector<float>& xyz, const std::vector<float>& queries) {
  std::vector<float> flann_copy = xyz;
  flann::KDTreeSingleIndex<flann::L2_Simple<float>> flann_tree(
      flann::Matrix<float>(flann_copy.data(), xyz.size() / 3, 3), flann::KDTreeSingleIndexParams(15));
  flann_tree.buildIndex();
  const NearestPointTree tree(xyz);
  ASSERT_EQ(tree.size(), int(xyz.size() / 3));
  for (size_t q = 0; q < queries.size() / 3; ++q) {
    float best = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < xyz.size() / 3; ++i) best = std::min(best, SquaredDistanceXyzOrder(&queries[3 * q], &xyz[3 * i]));
    int row = -1;
    float sq = -1.0f;
    ASSERT_TRUE(tree.Nearest(&queries[3 * q], &row, &sq));
    ASSERT_GE(row, 0);
    ASSERT_LT(row, tree.size());
    EXPECT_EQ(sq, best) << "query " << q;  // bit for bit
    EXPECT_EQ(SquaredDistanceXyzOrder(&queries[3 * q], &xyz[3 * row]), best) << "query " << q;
    flann::KNNResultSet<float> result(1);
    flann_tree.findNeighbors(result, &queries[3 * q], flann::SearchParams(-1, 0.0f, true));
    size_t flann_row = 0;
    float flann_sq = 0.0f;
    result.copy(&flann_row, &flann_sq, 1);
    EXPECT_EQ(size_t(row), flann_row) << "query " << q;  // the same point among ties
    EXPECT_EQ(sq, flann_sq) << "query " << q;
    // NearestBelow, bounded just above some row's distance (ICP's previous neighbour): the same row.
    const size_t some = (q * 7919) % (xyz.size() / 3);
    const float bound = SquaredDistanceXyzOrder(&queries[3 * q], &xyz[3 * some]) * (1.0f + 1e-4f) + 1e-12f;
    int bounded_row = -1;
    float bounded_sq = -1.0f;
    ASSERT_TRUE(tree.NearestBelow(&queries[3 * q], bound, &bounded_row, &bounded_sq)) << "query " << q;
    EXPECT_EQ(bounded_row, row) << "query " << q;
    EXPECT_EQ(bounded_sq, sq) << "query " << q;
    // NearestTwoBelow: the same row, and the other rows' smallest distance (brute force).
    float other_sq = -1.0f;
    ASSERT_TRUE(tree.NearestTwoBelow(&queries[3 * q], std::numeric_limits<float>::max(), &bounded_row, &bounded_sq,
                                     &other_sq));
    EXPECT_EQ(bounded_row, row) << "query " << q;
    EXPECT_EQ(bounded_sq, sq) << "query " << q;
    float second = std::numeric_limits<float>::max();
    for (size_t i = 0; i < xyz.size() / 3; ++i) {
      if (int(i) != row) second = std::min(second, SquaredDistanceXyzOrder(&queries[3 * q], &xyz[3 * i]));
    }
    EXPECT_EQ(other_sq, second) << "query " << q;
    // Bounded at the nearest distance itself: nothing lies below it.
    EXPECT_FALSE(tree.NearestBelow(&queries[3 * q], best, &bounded_row, &bounded_sq)) << "query " << q;
  }
}

TEST(NearestPointTreeTest, ExactNearestOnASurfaceWithNearAndFarQueries) {
  std::mt19937 rng(7);
  std::normal_distribution<float> n(0.0f, 0.1f);
  std::vector<float> xyz, queries;
  for (int i = 0; i < 5000; ++i) {
    const float x = n(rng), y = n(rng);
    xyz.insert(xyz.end(), {x, y, 0.8f + 0.3f * x * y + 0.002f * n(rng)});
  }
  for (int i = 0; i < 400; ++i) {
    const float x = n(rng), y = n(rng);
    const float spread = i % 4 == 0 ? 2.0f : 0.01f;  // every fourth query far from the surface
    queries.insert(queries.end(), {x, y, 0.8f + spread * n(rng)});
  }
  ExpectExact(xyz, queries);
}

TEST(NearestPointTreeTest, DuplicatesGridTiesAndTinyClouds) {
  std::vector<float> grid;  // a 10 x 10 x 10 grid, every point twice: many exact ties
  for (int i = 0; i < 1000; ++i) {
    const float p[3] = {0.01f * (i % 10), 0.01f * (i / 10 % 10), 0.01f * (i / 100)};
    grid.insert(grid.end(), {p[0], p[1], p[2], p[0], p[1], p[2]});
  }
  std::vector<float> queries;
  for (int i = 0; i < 300; ++i) queries.insert(queries.end(), {0.005f * (i % 21), 0.0033f * (i % 31), 0.0071f * (i % 13)});
  ExpectExact(grid, queries);
  ExpectExact({0.1f, 0.2f, 0.3f}, queries);                       // one point
  ExpectExact({0.f, 0.f, 0.f, 1.f, 1.f, 1.f, 0.5f, 0.f, 0.f}, queries);  // fewer than a leaf

  const NearestPointTree empty(std::vector<float>{});
  int row = 0;
  float sq = 0.0f;
  EXPECT_FALSE(empty.Nearest(queries.data(), &row, &sq));
}

}  // namespace
}  // namespace perceptbench
