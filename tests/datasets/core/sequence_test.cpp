#include "datasets/core/sequence.h"

#include <gtest/gtest.h>

namespace perceptbench {
namespace {

TEST(InMemoryFrameSourceTest, ServesFramesInOrderAndRejectsOutOfRange) {
  std::vector<SequenceFrame> frames(3);
  Trajectory truth;
  for (size_t i = 0; i < frames.size(); ++i) {
    frames[i].index = i;
    frames[i].timestamp_s = 0.5 * i;
    frames[i].depth = DepthImage(4, 3, 1, 1.0f + i);
    truth.push_back(StampedPose{0.5 * i, Eigen::Vector3d(double(i), 0, 0), Eigen::Quaterniond::Identity()});
  }
  InMemoryFrameSource source("three", frames, truth);
  EXPECT_EQ(source.Name(), "three");
  ASSERT_EQ(source.size(), 3u);
  Result<SequenceFrame> second = source.Frame(1);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second.value().index, 1u);
  EXPECT_DOUBLE_EQ(second.value().timestamp_s, 0.5);
  EXPECT_FLOAT_EQ(second.value().depth.at(2, 1), 2.0f);
  EXPECT_FALSE(second.value().odometry.has_value());
  ASSERT_EQ(source.GroundTruth().size(), 3u);
  EXPECT_DOUBLE_EQ(source.GroundTruth()[2].translation.x(), 2.0);
  Result<SequenceFrame> beyond = source.Frame(3);
  ASSERT_FALSE(beyond.ok());
  EXPECT_NE(beyond.status().message().find("three: frame 3 out of range"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench
