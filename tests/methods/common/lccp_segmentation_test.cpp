// Supervoxels + LCCP above the dominant plane on ray-cast table-top clouds: separated boxes are one
// segment each, and two touching boxes whose junction is concave are two where Euclidean clustering
// makes one.
#include "methods/common/lccp_segmentation.h"

#include <gtest/gtest.h>

#include "tests/methods/common/synthetic_tabletop.h"

namespace perceptbench {
namespace {

using testing_tabletop::BestIou;

TabletopSegmentationParams LccpTestTable() {
  TabletopSegmentationParams p;
  p.min_cluster_points = 100;  // used by the Euclidean comparison only
  return p;
}

LccpSegmentationParams LccpTestParams() {
  LccpSegmentationParams p;
  p.min_cluster_points = 100;  // the boxes hold ~1000-4000 pixels each at 320 x 240
  return p;
}

TEST(LccpSegmentationTest, SeparatedBoxesAreOneSegmentEach) {
  const auto scene = testing_tabletop::TwoSeparatedBoxes();
  auto seg = SegmentLccp(scene.cloud, LccpTestTable(), LccpTestParams());
  ASSERT_TRUE(seg.ok()) << seg.status().message();
  EXPECT_NEAR(seg->d, 0.7, 2e-3);  // the camera's distance to the table
  ASSERT_EQ(seg->clusters.size(), 2u);
  for (int k = 0; k < 2; ++k) EXPECT_GT(BestIou(scene.BoxPixels(k), seg->clusters), 0.85) << "box " << k;
  for (const auto& c : seg->clusters) {
    for (int i : c) EXPECT_NE(scene.hit[i], 0) << "table pixel " << i << " in a segment";
  }
}

TEST(LccpSegmentationTest, ConcaveJunctionSeparatesTouchingBoxes) {
  const auto scene = testing_tabletop::TwoTouchingBoxes();
  auto euclidean = SegmentTabletop(scene.cloud, LccpTestTable());
  ASSERT_TRUE(euclidean.ok()) << euclidean.status().message();
  EXPECT_EQ(euclidean->clusters.size(), 1u);  // touching: one Euclidean cluster
  auto seg = SegmentLccp(scene.cloud, LccpTestTable(), LccpTestParams());
  ASSERT_TRUE(seg.ok()) << seg.status().message();
  ASSERT_EQ(seg->clusters.size(), 2u);
  for (int k = 0; k < 2; ++k) EXPECT_GT(BestIou(scene.BoxPixels(k), seg->clusters), 0.8) << "box " << k;
}

TEST(LccpSegmentationTest, BadParamsNameTheField) {
  LccpSegmentationParams bad = LccpTestParams();
  bad.seed_resolution_m = 0.001;  // below the voxel resolution
  auto r = SegmentLccp(testing_tabletop::TwoSeparatedBoxes().cloud, LccpTestTable(), bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("seed_resolution_m"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace perceptbench
