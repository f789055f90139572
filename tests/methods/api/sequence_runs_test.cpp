// The sequence trial loops: a frame the source cannot produce is a failed step and the loop goes on.
#include "methods/api/sequence_runs.h"

#include <gtest/gtest.h>

#include <atomic>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "methods/baselines/gicp_odometry/gicp_odometry.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench {
namespace {

// The conformance drive with frame `broken` failing like a missing depth PNG.
class BrokenFrameSource final : public FrameSource {
 public:
  BrokenFrameSource(InMemoryFrameSource inner, size_t broken) : inner_(std::move(inner)), broken_(broken) {}
  std::string Name() const override { return "broken"; }
  size_t size() const override { return inner_.size(); }
  Result<SequenceFrame> Frame(size_t i) override {
    if (i == broken_) return IoError("depth/000002.png: no such file");
    return inner_.Frame(i);
  }
  const Trajectory& GroundTruth() const override { return inner_.GroundTruth(); }

 private:
  InMemoryFrameSource inner_;
  size_t broken_;
};

TEST(SequenceRunsTest, AFrameTheSourceCannotProduceIsAFailedStepAndTheRunGoesOn) {
  BrokenFrameSource source(testing::RoomSequence("drive", testing::ConformanceRoom(), testing::ForwardPath(),
                                                 testing::SmallCamera()),
                           2);
  GicpOdometry odometry{GicpOdometryParams()};
  const OdometryRun run = RunOdometry(odometry, source, {});
  ASSERT_EQ(run.steps.size(), source.size());
  EXPECT_EQ(run.steps[2].index, 2u);
  EXPECT_EQ(run.steps[2].status.code(), StatusCode::kIoError);
  EXPECT_NE(run.steps[2].status.message().find("broken: frame 2"), std::string::npos) << run.steps[2].status.message();
  for (size_t i = 0; i < run.steps.size(); ++i) {
    if (i != 2) EXPECT_TRUE(run.steps[i].status.ok()) << i << ": " << run.steps[i].status.message();
  }
  EXPECT_EQ(run.result.trajectory.size(), source.size() - 1);
}

// The drive whose Frame(i) raises the stop flag, as a Ctrl-C while frame i is being rendered.
class StopAtFrameSource final : public FrameSource {
 public:
  StopAtFrameSource(InMemoryFrameSource inner, size_t at, std::atomic<bool>* flag)
      : inner_(std::move(inner)), at_(at), flag_(flag) {}
  std::string Name() const override { return "stopping"; }
  size_t size() const override { return inner_.size(); }
  Result<SequenceFrame> Frame(size_t i) override {
    if (i == at_) flag_->store(true);
    return inner_.Frame(i);
  }
  const Trajectory& GroundTruth() const override { return inner_.GroundTruth(); }

 private:
  InMemoryFrameSource inner_;
  size_t at_;
  std::atomic<bool>* flag_;
};

TEST(SequenceRunsTest, AStopRequestEndsTheLoopBeforeTheNextFrame) {
  std::atomic<bool> flag{false};
  StopAtFrameSource source(testing::RoomSequence("drive", testing::ConformanceRoom(), testing::ForwardPath(),
                                                 testing::SmallCamera()),
                           2, &flag);
  ASSERT_GT(source.size(), 4u);
  GicpOdometry odometry{GicpOdometryParams()};
  const OdometryRun run = RunOdometry(odometry, source, {}, StopToken(&flag));
  EXPECT_TRUE(run.begin.ok());
  EXPECT_EQ(run.steps.size(), 3u);  // frames 0, 1 and 2 (whose rendering saw the request)
  EXPECT_EQ(run.stopped.code(), StatusCode::kUnavailable);
  EXPECT_NE(run.stopped.message().find("stopping: frame 3 of"), std::string::npos) << run.stopped.message();
  EXPECT_TRUE(run.result.trajectory.empty());  // End was not called
  flag = false;
  StopAtFrameSource unstopped(testing::RoomSequence("drive", testing::ConformanceRoom(), testing::ForwardPath(),
                                                    testing::SmallCamera()),
                              source.size(), &flag);
  const OdometryRun full = RunOdometry(odometry, unstopped, {}, StopToken(&flag));
  EXPECT_TRUE(full.stopped.ok());
  EXPECT_EQ(full.steps.size(), source.size());
  EXPECT_EQ(full.result.trajectory.size(), source.size());
}

TEST(SequenceRunsTest, ABeginErrorRunsNoStep) {
  InMemoryFrameSource source("drive", {});
  GicpOdometry odometry{GicpOdometryParams()};
  OdometrySetup bad;
  bad.T_world_first_camera.matrix()(0, 3) = std::numeric_limits<double>::quiet_NaN();
  const OdometryRun run = RunOdometry(odometry, source, bad);
  EXPECT_FALSE(run.begin.ok());
  EXPECT_TRUE(run.steps.empty());
}

}  // namespace
}  // namespace perceptbench
