#include "methods/baselines/opencv_images/box_suppression.h"

#include <gtest/gtest.h>

namespace perceptbench {
namespace {

Detection2d Box(const std::string& label, double score, double x, double y, double side = 10) {
  Detection2d d;
  d.label = label;
  d.score = score;
  d.box = {x, y, x + side, y + side};
  return d;
}

TEST(BoxSuppressionTest, GeometricScalesSpanTheRange) {
  const std::vector<double> s = GeometricScales(0.5, 2.0, 3);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[0], 0.5);
  EXPECT_DOUBLE_EQ(s[1], 1.0);
  EXPECT_DOUBLE_EQ(s[2], 2.0);
  EXPECT_EQ(GeometricScales(0.7, 1.3, 1), std::vector<double>{0.7});
}

TEST(BoxSuppressionTest, IouOfHandComputedBoxes) {
  EXPECT_DOUBLE_EQ(BoxIou({0, 0, 10, 10}, {5, 0, 15, 10}), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(BoxIou({0, 0, 10, 10}, {10, 0, 20, 10}), 0.0);
  EXPECT_DOUBLE_EQ(BoxIou({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
}

TEST(BoxSuppressionTest, KeepsTheBestOfOverlappingBoxesOfOneLabelOnly) {
  const std::vector<Detection2d> kept = SuppressPerLabel(
      {Box("a", 0.5, 1, 0), Box("a", 0.9, 0, 0), Box("b", 0.7, 0, 0), Box("a", 0.4, 50, 50)}, 0.3);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].label, "a");  // 0.9
  EXPECT_DOUBLE_EQ(kept[0].score, 0.9);
  EXPECT_EQ(kept[1].label, "b");  // another label at the same place is kept
  EXPECT_DOUBLE_EQ(kept[2].score, 0.4);  // far away
}

}  // namespace
}  // namespace perceptbench
