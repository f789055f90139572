#include "experiments/families/p01_cvfh/tabletop_segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace perceptbench::experiments::p01 {
namespace {

// A table plane 1 m in front of the camera (camera frame z forward) and two boxes of points 10 cm
// above it (towards the camera), 10 cm apart, plus NaN points.
pcl::PointCloud<pcl::PointXYZRGB> TwoBoxesOnAPlane() {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  auto add = [&](double x, double y, double z) {
    pcl::PointXYZRGB p;
    p.x = x;
    p.y = y;
    p.z = z;
    cloud.push_back(p);
  };
  for (int i = -50; i <= 50; ++i) {
    for (int j = -50; j <= 50; ++j) add(i * 0.01, j * 0.01, 1.0);
  }
  for (double cx : {-0.1, 0.1}) {
    for (int i = 0; i < 10; ++i) {
      for (int j = 0; j < 10; ++j) {
        for (int k = 0; k < 5; ++k) add(cx + i * 0.005 - 0.025, j * 0.005 - 0.025, 0.9 + k * 0.01);
      }
    }
  }
  pcl::PointXYZRGB nan;
  nan.x = nan.y = nan.z = std::numeric_limits<float>::quiet_NaN();
  cloud.push_back(nan);
  cloud.is_dense = true;  // wrong on purpose: the segmentation must not trust it
  return cloud;
}

TEST(TabletopSegmentationTest, FindsThePlaneAndOneClusterPerObject) {
  const auto cloud = TwoBoxesOnAPlane();
  TabletopSegmentationParams p;
  p.min_cluster_points = 50;
  auto seg = SegmentTabletop(cloud, p);
  ASSERT_TRUE(seg.ok()) << seg.status().message();
  EXPECT_NEAR(seg->normal.z(), -1.0, 1e-3);  // towards the camera
  EXPECT_NEAR(seg->d, 1.0, 1e-3);
  EXPECT_EQ(seg->plane_inliers, 101 * 101);
  ASSERT_EQ(seg->clusters.size(), 2u);
  EXPECT_EQ(seg->clusters[0].size(), 500u);
  EXPECT_EQ(seg->clusters[1].size(), 500u);
  for (const auto& c : seg->clusters) {
    for (int i : c) EXPECT_GE(i, 101 * 101);  // no plane point in a cluster
  }
}

TEST(TabletopSegmentationTest, ToleranceAboveTheGapMergesObjects) {
  TabletopSegmentationParams p;
  p.min_cluster_points = 50;
  p.cluster_tolerance_m = 0.2;
  auto seg = SegmentTabletop(TwoBoxesOnAPlane(), p);
  ASSERT_TRUE(seg.ok());
  EXPECT_EQ(seg->clusters.size(), 1u);
}

TEST(TabletopSegmentationTest, BadInput) {
  pcl::PointCloud<pcl::PointXYZRGB> empty;
  EXPECT_FALSE(SegmentTabletop(empty, {}).ok());
  TabletopSegmentationParams p;
  p.cluster_tolerance_m = -1;
  auto r = SegmentTabletop(TwoBoxesOnAPlane(), p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("cluster_tolerance_m"), std::string::npos);
}

// The `segmentation:` block of the p01 experiment files: keys override the defaults, bad values are
// rejected with the file position.
TEST(TabletopSegmentationTest, ReadsTheSegmentationBlock) {
  auto node = ConfigNode::LoadString("cluster_tolerance_m: 0.03\nmin_cluster_points: 50\n", "seg.yaml");
  ASSERT_TRUE(node.ok()) << node.status().message();
  TabletopSegmentationParams params;
  const double plane = params.plane_distance_m;
  ASSERT_TRUE(ReadTabletopSegmentationParams(*node, &params).ok());
  EXPECT_DOUBLE_EQ(params.cluster_tolerance_m, 0.03);
  EXPECT_EQ(params.min_cluster_points, 50);
  EXPECT_DOUBLE_EQ(params.plane_distance_m, plane);  // untouched default

  auto bad = ConfigNode::LoadString("min_height_m: 0.5\nmax_height_m: 0.1\n", "seg.yaml");
  ASSERT_TRUE(bad.ok());
  const Status s = ReadTabletopSegmentationParams(*bad, &params);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("seg.yaml"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("min_height_m"), std::string::npos) << s.message();
}

TEST(WilsonIntervalTest, MatchesTheClosedForm) {
  // Reference values from the formula (Wilson 1927) evaluated independently in Python.
  const auto a = Wilson(26, 31);
  EXPECT_NEAR(a.low, 0.673656, 1e-6);
  EXPECT_NEAR(a.high, 0.929074, 1e-6);
  const auto b = Wilson(31, 31);
  EXPECT_NEAR(b.low, 0.889745, 1e-6);
  EXPECT_DOUBLE_EQ(b.high, 1.0);
  const auto c = Wilson(5, 10);
  EXPECT_NEAR(c.low, 0.236593, 1e-6);
  EXPECT_NEAR(c.high, 0.763407, 1e-6);
  const auto none = Wilson(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

}  // namespace
}  // namespace perceptbench::experiments::p01
