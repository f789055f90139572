#include "experiments/families/spec_readers.h"

#include <gtest/gtest.h>

#include "methods/common/tabletop_segmentation.h"

namespace perceptbench::experiments {
namespace {

// The `segmentation:` block of the p01 experiment files: keys override the defaults, bad values are
// rejected with the file position.
TEST(SpecReadersTest, ReadsTheTabletopSegmentationBlock) {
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

}  // namespace
}  // namespace perceptbench::experiments
