#include "methods/baselines/opencv_rgbd_odometry/opencv_rgbd_odometry.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "methods/api/sequence_runs.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench {
namespace {

// The conformance room's forward drive (8 noise-free 0.1 m steps at 64 x 48): the default
// (photometric + ICP) tracks every frame, the last within 5 cm.
TEST(OpencvRgbdOdometry, DefaultTracksTheNoiseFreeForwardDrive) {
  for (const char* algorithm : {"rgbd_icp"}) {
    auto m = OpencvRgbdOdometry::Create({{"algorithm", algorithm}});
    ASSERT_TRUE(m.ok()) << m.status().message();
    InMemoryFrameSource source = testing::RoomSequence("forward", testing::ConformanceRoom(), testing::ForwardPath(),
                                                       testing::SmallCamera());
    const OdometryRun run = RunOdometry(**m, source, {});
    size_t ok = 0;
    for (const auto& step : run.steps) ok += step.status.ok() ? 1 : 0;
    EXPECT_EQ(ok, source.size()) << algorithm;
    const Pose truth = source.GroundTruth().front().pose().inverse() * source.GroundTruth().back().pose();
    EXPECT_LT((run.steps.back().T_world_camera.translation() - truth.translation()).norm(), 0.05) << algorithm;
  }
}

}  // namespace
}  // namespace perceptbench
