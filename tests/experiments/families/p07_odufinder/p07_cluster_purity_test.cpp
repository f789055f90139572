// MeasureClusterPurity (experiments/families/p07_odufinder/p07_cluster_purity.h) on a hand-made mask:
// two products side by side, three clusters (pure, merged, too small to be queried).
#include "experiments/families/p07_odufinder/p07_cluster_purity.h"

#include <gtest/gtest.h>

namespace perceptbench::experiments::p07 {
namespace {

// A 20 x 10 mask: product id 1 in columns 0-9, id 2 in columns 10-19 (ids from 1: first_product_id 1).
MaskImage TwoProducts() {
  MaskImage mask(20, 10, 1);
  for (int v = 0; v < 10; ++v) {
    for (int u = 0; u < 20; ++u) mask.at(u, v) = u < 10 ? 1 : 2;
  }
  return mask;
}

TEST(P07ClusterPurityTest, HandCountedClusters) {
  // Cluster 0: 5 keypoints on product 1 (pure). Cluster 1: 3 on product 2, 2 on product 1 (merged,
  // purity 3/5). Cluster 2: 2 keypoints, below s_cluster 4.
  const std::vector<perceptbench::p07::PointUv> uv{{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5},
                                {11, 1}, {12, 2}, {13, 3}, {8, 4}, {9, 5},
                                {15, 5}, {16, 6}};
  const std::vector<int> cluster{0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2};
  const ClusterPurity p = MeasureClusterPurity(uv, cluster, 4, TwoProducts(), 1, 2);
  EXPECT_EQ(p.clustered, 10);
  EXPECT_EQ(p.majority, 5 + 3);
  EXPECT_EQ(p.merged, 1) << "2 of 5 keypoints (40 %) of cluster 1 are on the second product";
  EXPECT_EQ(p.covered, 1) << "product 1 has a pure cluster; product 2's cluster has purity 0.6 < 0.8";
}

TEST(P07ClusterPurityTest, KeypointsOffEveryProductCountAgainstPurity) {
  MaskImage mask = TwoProducts();
  for (int v = 0; v < 10; ++v) mask.at(0, v) = 0;  // column 0 is background
  const std::vector<perceptbench::p07::PointUv> uv{{0, 1}, {0, 2}, {1, 3}, {2, 4}};
  const ClusterPurity p = MeasureClusterPurity(uv, {0, 0, 0, 0}, 4, mask, 1, 2);
  EXPECT_EQ(p.clustered, 4);
  EXPECT_EQ(p.majority, 2);
  EXPECT_EQ(p.merged, 0) << "background is no second product";
  EXPECT_EQ(p.covered, 0);
}

TEST(P07ClusterPurityTest, IdsBeyondTheProductCountAreNoProduct) {
  // Only product index 0 (id 1) is in view: id 2 counts as off every product.
  const std::vector<perceptbench::p07::PointUv> uv{{11, 1}, {12, 2}, {13, 3}, {1, 1}};
  const ClusterPurity p = MeasureClusterPurity(uv, {0, 0, 0, 0}, 1, TwoProducts(), 1, 1);
  EXPECT_EQ(p.majority, 1);
  EXPECT_EQ(p.covered, 0);
}

}  // namespace
}  // namespace perceptbench::experiments::p07
