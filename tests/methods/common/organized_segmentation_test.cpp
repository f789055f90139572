// The organized segmenter (normals, multi-plane segmentation, connected components) on ray-cast
// organized table-top clouds: separated boxes are one cluster each and the table is not in any.
#include "methods/common/organized_segmentation.h"

#include <gtest/gtest.h>

#include "tests/methods/common/synthetic_tabletop.h"

namespace perceptbench {
namespace {

using testing_tabletop::BestIou;

OrganizedSegmentationParams OrganizedTestParams() {
  OrganizedSegmentationParams p;
  p.min_cluster_points = 100;  // the cubes hold ~1000-2000 pixels each at 320 x 240
  return p;
}

TEST(OrganizedSegmentationTest, SeparatedBoxesAreOneClusterEach) {
  const auto scene = testing_tabletop::TwoSeparatedBoxes();
  auto seg = SegmentOrganized(scene.cloud, TabletopSegmentationParams{}, OrganizedTestParams());
  ASSERT_TRUE(seg.ok()) << seg.status().message();
  // The table z = 0 seen from (0, -0.7, 0.7): d is the camera's height above it, 0.7 m.
  EXPECT_NEAR(seg->d, 0.7, 2e-3);
  ASSERT_EQ(seg->clusters.size(), 2u);
  for (int k = 0; k < 2; ++k) EXPECT_GT(BestIou(scene.BoxPixels(k), seg->clusters), 0.85) << "box " << k;
  for (const auto& c : seg->clusters) {
    for (int i : c) EXPECT_NE(scene.hit[i], 0) << "table pixel " << i << " in a cluster";
  }
  EXPECT_TRUE(std::is_sorted(seg->clusters[0].begin(), seg->clusters[0].end()));
  EXPECT_GE(seg->clusters[0].size(), seg->clusters[1].size());
}

// The plane comparator PCL uses without the edge-aware one finds the same objects.
TEST(OrganizedSegmentationTest, PlainPlaneComparatorFindsTheSameBoxes) {
  const auto scene = testing_tabletop::TwoSeparatedBoxes();
  OrganizedSegmentationParams p = OrganizedTestParams();
  p.edge_aware = false;
  auto seg = SegmentOrganized(scene.cloud, TabletopSegmentationParams{}, p);
  ASSERT_TRUE(seg.ok()) << seg.status().message();
  ASSERT_EQ(seg->clusters.size(), 2u);
  for (int k = 0; k < 2; ++k) EXPECT_GT(BestIou(scene.BoxPixels(k), seg->clusters), 0.85) << "box " << k;
}

// Touching boxes are connected pixel to pixel: the Euclidean comparator joins them, as Euclidean
// clustering does (the case LCCP is for, lccp_segmentation_test.cpp).
TEST(OrganizedSegmentationTest, TouchingBoxesAreJoined) {
  const auto scene = testing_tabletop::TwoTouchingBoxes();
  auto seg = SegmentOrganized(scene.cloud, TabletopSegmentationParams{}, OrganizedTestParams());
  ASSERT_TRUE(seg.ok()) << seg.status().message();
  ASSERT_EQ(seg->clusters.size(), 1u);
}

TEST(OrganizedSegmentationTest, BadInput) {
  pcl::PointCloud<pcl::PointXYZRGB> unorganized = testing_tabletop::TwoSeparatedBoxes().cloud;
  unorganized.width = static_cast<uint32_t>(unorganized.size());
  unorganized.height = 1;
  auto r = SegmentOrganized(unorganized, TabletopSegmentationParams{}, OrganizedTestParams());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("organized"), std::string::npos) << r.status().message();
  OrganizedSegmentationParams bad = OrganizedTestParams();
  bad.cluster_distance_m = 0;
  r = SegmentOrganized(testing_tabletop::TwoSeparatedBoxes().cloud, TabletopSegmentationParams{}, bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("cluster_distance_m"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace perceptbench
