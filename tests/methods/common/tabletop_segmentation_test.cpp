#include "methods/common/tabletop_segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace perceptbench {
namespace {

// A table plane 1 m in front of the camera (camera frame z forward) and two boxes of points 6-10 cm
// above it (towards the camera), 10 cm apart, plus NaN points; `far_box_height_m` > 0 adds a third
// box that far above the plane.
pcl::PointCloud<pcl::PointXYZRGB> TwoBoxesOnAPlane(double far_box_height_m = 0) {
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
  if (far_box_height_m > 0) {
    for (int i = 0; i < 10; ++i) {
      for (int j = 0; j < 10; ++j) add(0.3 + i * 0.005, j * 0.005, 1.0 - far_box_height_m);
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

// p15's settings: plane fitted on every point with 200 iterations, heights in float, no upper height
// bound, no cluster size cap. They find the same objects, and the far box is kept.
TEST(TabletopSegmentationTest, P15SettingsFindTheSameObjectsAndKeepHighPoints) {
  TabletopSegmentationParams p15;
  p15.plane_max_iterations = 200;
  p15.plane_fit_stride = 1;
  p15.height_arithmetic = PlaneHeightArithmetic::kFloat;
  p15.max_height_m = std::numeric_limits<double>::infinity();
  p15.min_cluster_points = 50;
  p15.max_cluster_points = std::numeric_limits<int>::max();
  ASSERT_TRUE(p15.Validate().ok());
  TabletopSegmentationParams p01;
  p01.min_cluster_points = 50;
  const auto cloud = TwoBoxesOnAPlane(/*far_box_height_m=*/0.8);
  auto a = SegmentTabletop(cloud, p15);
  auto b = SegmentTabletop(cloud, p01);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_NEAR(a->normal.z(), -1.0, 1e-3);
  EXPECT_NEAR(a->d, 1.0, 1e-3);
  ASSERT_EQ(a->clusters.size(), 3u);  // the two boxes and the box 0.8 m up
  ASSERT_EQ(b->clusters.size(), 2u);  // max_height_m = 0.6 drops the far box
  EXPECT_EQ(a->clusters[0], b->clusters[0]);
  EXPECT_EQ(a->clusters[1], b->clusters[1]);
  EXPECT_EQ(a->clusters[2].size(), 100u);
}

TEST(TabletopSegmentationTest, ClustersAreAscendingIndicesLargestFirst) {
  TabletopSegmentationParams p;
  p.min_cluster_points = 50;
  p.max_height_m = 1.0;
  auto seg = SegmentTabletop(TwoBoxesOnAPlane(/*far_box_height_m=*/0.8), p);
  ASSERT_TRUE(seg.ok());
  ASSERT_EQ(seg->clusters.size(), 3u);
  for (size_t c = 0; c < seg->clusters.size(); ++c) {
    EXPECT_TRUE(std::is_sorted(seg->clusters[c].begin(), seg->clusters[c].end()));
    if (c > 0) EXPECT_GE(seg->clusters[c - 1].size(), seg->clusters[c].size());
  }
}

}  // namespace
}  // namespace perceptbench
