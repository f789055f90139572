// Conformance suite of the odometry family: the same checks over every registered
// OdometryEstimator, on the analytic box room (sequence_conformance_data.h).
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "methods/api/sequence_runs.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench {
namespace {

std::vector<std::string> OdometryNames() { return testing::BuiltinRegistries().odometry.Names(); }

void ExpectSameOdometryRun(const OdometryRun& a, const OdometryRun& b, const std::string& what) {
  ASSERT_EQ(a.steps.size(), b.steps.size()) << what;
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].status.code(), b.steps[i].status.code()) << what << " step " << i;
    EXPECT_EQ(a.steps[i].T_world_camera.matrix(), b.steps[i].T_world_camera.matrix()) << what << " step " << i;
  }
  ASSERT_EQ(a.result.map.points.size(), b.result.map.points.size()) << what;
  for (size_t i = 0; i < a.result.map.points.size(); ++i) {
    ASSERT_EQ(a.result.map.points[i], b.result.map.points[i]) << what << " map point " << i;
  }
}

class OdometryConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<OdometryEstimator> Make() const {
    auto m = testing::BuiltinRegistries().odometry.Create(GetParam(), nlohmann::json::object());
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
  InMemoryFrameSource Forward() const {
    return testing::RoomSequence("forward", testing::ConformanceRoom(), testing::ForwardPath(), testing::SmallCamera());
  }
  InMemoryFrameSource Other() const {
    return testing::RoomSequence("other", testing::ConformanceRoom(), testing::OtherPath(), testing::SmallCamera());
  }
};

TEST_P(OdometryConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(testing::BuiltinRegistries().odometry, GetParam());
}

// Noise-free 0.1 m steps: every method tracks them; the world is the first camera frame.
TEST_P(OdometryConformanceTest, TracksANoiseFreeSequence) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  InMemoryFrameSource source = Forward();
  const OdometryRun run = RunOdometry(*m, source, {});
  ASSERT_TRUE(run.begin.ok()) << run.begin.message();
  ASSERT_TRUE(run.result.status.ok()) << run.result.status.message();
  ASSERT_EQ(run.result.trajectory.size(), source.size());
  const Pose T_first = source.GroundTruth().front().pose();
  for (size_t i = 0; i < run.steps.size(); ++i) {
    ASSERT_TRUE(run.steps[i].status.ok()) << i << ": " << run.steps[i].status.message();
    EXPECT_EQ(run.steps[i].index, i);
    EXPECT_FALSE(run.steps[i].times.stages.empty());
    const Pose truth = T_first.inverse() * source.GroundTruth()[i].pose();
    EXPECT_LT((run.steps[i].T_world_camera.translation() - truth.translation()).norm(), 0.05) << "frame " << i;
    EXPECT_EQ(run.result.trajectory[i].timestamp_s, source.GroundTruth()[i].timestamp_s);
  }
  EXPECT_TRUE(run.steps.front().T_world_camera.isApprox(Pose::Identity())) << "world = first camera frame";
}

TEST_P(OdometryConformanceTest, BadFramesGiveAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  InMemoryFrameSource source = Forward();
  SequenceFrame good = source.Frame(0).value();
  EXPECT_FALSE(m->Step(good).status.ok()) << "Step before Begin";
  EXPECT_FALSE(m->End().status.ok()) << "End before Begin";
  ASSERT_TRUE(m->Begin({}).ok());
  SequenceFrame no_depth = good;
  no_depth.depth = DepthImage();
  SequenceFrame wrong_size = good;
  wrong_size.intrinsics = CameraIntrinsics::KinectV1(32, 24);
  SequenceFrame all_zero = good;
  all_zero.depth = DepthImage(good.depth.width, good.depth.height, 1, 0.0f);
  for (const SequenceFrame& bad : {no_depth, wrong_size, all_zero}) EXPECT_FALSE(m->Step(bad).status.ok());
  EXPECT_FALSE(m->End().status.ok()) << "no frame was usable";
  ASSERT_TRUE(m->Begin({}).ok());
  EXPECT_TRUE(m->Step(good).status.ok()) << "a bad frame does not poison the next trial";
  EXPECT_FALSE(m->Step(no_depth).status.ok());
  EXPECT_TRUE(m->Step(source.Frame(1).value()).status.ok()) << "nor the next frame";
}

TEST_P(OdometryConformanceTest, IsDeterministicAcrossInstances) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  InMemoryFrameSource source = Forward();
  ExpectSameOdometryRun(RunOdometry(*a, source, {}), RunOdometry(*b, source, {}), "two instances");
  ExpectSameOdometryRun(RunOdometry(*a, source, {}), RunOdometry(*b, source, {}), "Begin again");
}

TEST_P(OdometryConformanceTest, InterleavedInstancesMatchSeparateRuns) {
  InMemoryFrameSource forward = Forward(), other = Other();
  auto alone = Make();
  ASSERT_NE(alone, nullptr);
  const OdometryRun forward_alone = RunOdometry(*alone, forward, {});
  const OdometryRun other_alone = RunOdometry(*alone, other, {});
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  OdometryRun ra, rb;
  ASSERT_TRUE(a->Begin({}).ok());
  ASSERT_TRUE(b->Begin({}).ok());
  for (size_t i = 0; i < forward.size(); ++i) {
    ra.steps.push_back(a->Step(forward.Frame(i).value()));
    rb.steps.push_back(b->Step(other.Frame(i).value()));
  }
  ra.result = a->End();
  rb.result = b->End();
  ExpectSameOdometryRun(forward_alone, ra, "forward interleaved");
  ExpectSameOdometryRun(other_alone, rb, "other interleaved");
}

INSTANTIATE_TEST_SUITE_P(AllOdometry, OdometryConformanceTest, ::testing::ValuesIn(OdometryNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
