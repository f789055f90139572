// SerialKdTree answers exactly as pcl::search::KdTree (the tree it replaces to skip PCL's per-query
// OpenMP region): the same neighbours with the same squared distances, for k-NN and radius queries,
// sorted and unsorted, over a cloud with non-finite points and through an index subset; and PCL's
// NormalEstimation gives the same normals with either tree.
#include "methods/api/serial_kdtree.h"

#include <gtest/gtest.h>
#include <pcl/features/normal_3d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace perceptbench {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr RandomCloud(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < n; ++i) {
    // A noisy plane patch (as a table-top view) with every 50th point non-finite.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (i % 50 == 7) {
      cloud->push_back(pcl::PointXYZ(nan, nan, nan));
    } else {
      const float x = u(rng), y = u(rng);
      cloud->push_back(pcl::PointXYZ(x, y, 0.8f + 0.3f * x * x + 0.002f * u(rng)));
    }
  }
  cloud->is_dense = false;
  return cloud;
}

// Same set of (index, squared distance) pairs; with `ordered` also the same order.
void ExpectSameNeighbours(pcl::Indices a, std::vector<float> da, pcl::Indices b, std::vector<float> db, bool ordered,
                          const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  std::vector<std::pair<int, float>> pa, pb;
  for (size_t i = 0; i < a.size(); ++i) pa.emplace_back(a[i], da[i]), pb.emplace_back(b[i], db[i]);
  if (!ordered) std::sort(pa.begin(), pa.end()), std::sort(pb.begin(), pb.end());
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].first, pb[i].first) << what << " #" << i;
    EXPECT_FLOAT_EQ(pa[i].second, pb[i].second) << what << " #" << i;
  }
}

TEST(SerialKdTreeTest, SameNeighboursAsPclKdTree) {
  const auto cloud = RandomCloud(3000, 11);
  for (bool sorted : {true, false}) {
    pcl::search::KdTree<pcl::PointXYZ> pcl_tree(sorted);
    SerialKdTree<pcl::PointXYZ> ours(sorted);
    pcl_tree.setInputCloud(cloud);
    ours.setInputCloud(cloud);
    EXPECT_EQ(ours.size(), 3000u - 60u);  // the 60 non-finite points are not indexed
    for (int q = 0; q < 200; ++q) {
      const pcl::PointXYZ& p = (*cloud)[q * 13];
      if (!std::isfinite(p.x)) continue;
      pcl::Indices ia, ib;
      std::vector<float> da, db;
      pcl_tree.nearestKSearch(p, 10, ia, da);
      ours.nearestKSearch(p, 10, ib, db);
      ExpectSameNeighbours(ia, da, ib, db, /*ordered=*/true, "knn");
      pcl_tree.radiusSearch(p, 0.01, ia, da);
      ours.radiusSearch(p, 0.01, ib, db);
      ExpectSameNeighbours(ia, da, ib, db, /*ordered=*/sorted, sorted ? "radius sorted" : "radius");
      pcl_tree.radiusSearch(p, 0.01, ia, da, 5);
      ours.radiusSearch(p, 0.01, ib, db, 5);
      ASSERT_EQ(ia.size(), ib.size()) << "radius max_nn";
      EXPECT_EQ(ours.NearestSquaredDistance(p.getVector3fMap()), 0.0f);
    }
  }
}

TEST(SerialKdTreeTest, IndexSubsetReturnsIndicesIntoTheWholeCloud) {
  const auto cloud = RandomCloud(1000, 5);
  auto subset = pcl::make_shared<pcl::Indices>();
  for (int i = 0; i < 1000; i += 3) subset->push_back(i);
  pcl::search::KdTree<pcl::PointXYZ> pcl_tree;
  SerialKdTree<pcl::PointXYZ> ours;
  pcl_tree.setInputCloud(cloud, subset);
  ours.setInputCloud(cloud, subset);
  const pcl::PointXYZ query(0.0f, 0.0f, 0.8f);
  pcl::Indices ia, ib;
  std::vector<float> da, db;
  pcl_tree.nearestKSearch(query, 8, ia, da);
  ours.nearestKSearch(query, 8, ib, db);
  ExpectSameNeighbours(ia, da, ib, db, true, "subset knn");
  for (int i : ib) EXPECT_EQ(i % 3, 0);
}

TEST(SerialKdTreeTest, NormalEstimationGivesTheSameNormals) {
  const auto cloud = RandomCloud(2000, 3);
  auto normals_with = [&](pcl::search::Search<pcl::PointXYZ>::Ptr tree) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setSearchMethod(tree);
    ne.setRadiusSearch(0.015);
    pcl::PointCloud<pcl::Normal> out;
    ne.compute(out);
    return out;
  };
  const auto a = normals_with(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  const auto b = normals_with(std::make_shared<SerialKdTree<pcl::PointXYZ>>(true));
  ASSERT_EQ(a.size(), b.size());
  int finite = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i].normal_x)) {
      EXPECT_FALSE(std::isfinite(b[i].normal_x)) << i;
      continue;
    }
    ++finite;
    EXPECT_EQ(a[i].normal_x, b[i].normal_x) << i;  // bit-identical: same neighbours in the same order
    EXPECT_EQ(a[i].normal_y, b[i].normal_y) << i;
    EXPECT_EQ(a[i].normal_z, b[i].normal_z) << i;
    EXPECT_EQ(a[i].curvature, b[i].curvature) << i;
  }
  EXPECT_GT(finite, 1900);
}

}  // namespace
}  // namespace perceptbench
