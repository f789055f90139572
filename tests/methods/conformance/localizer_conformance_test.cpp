// Conformance suite of the localization family: the same checks over every registered Localizer,
// on the analytic box room and its occupancy grid (sequence_conformance_data.h).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "methods/api/sequence_runs.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"
#include "tests/methods/conformance/sequence_conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

std::vector<std::string> LocalizerNames() { return testing::BuiltinRegistries().localizers.Names(); }

void ExpectSameLocalizationRun(const LocalizationRun& a, const LocalizationRun& b, const std::string& what) {
  ASSERT_EQ(a.steps.size(), b.steps.size()) << what;
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].status.code(), b.steps[i].status.code()) << what << " step " << i;
    EXPECT_EQ(a.steps[i].pose, b.steps[i].pose) << what << " step " << i;
    EXPECT_EQ(a.steps[i].covariance, b.steps[i].covariance) << what << " step " << i;
  }
}

class LocalizerConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Localizer> Make() const {
    auto m = testing::BuiltinRegistries().localizers.Create(GetParam(), nlohmann::json::object());
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
  // The map (grid and planes), a belief 10 cm / 3 degrees (1 sigma) around the true start.
  LocalizationSetup Setup(const Eigen::Vector3d& start, uint64_t seed = 7) const {
    LocalizationSetup setup;
    setup.map.grid = std::make_shared<const worlds::OccupancyGrid>(testing::RoomGrid(testing::ConformanceRoom()));
    setup.map.planes = std::make_shared<const Mesh>(testing::RoomPlanesMesh(testing::ConformanceRoom()));
    const Eigen::Vector3d sigma(0.1, 0.1, 0.05);
    setup.initial = PoseBelief::Gaussian(start, sigma.cwiseAbs2().asDiagonal());
    setup.seed = seed;
    return setup;
  }
  InMemoryFrameSource Sequence(const std::vector<Eigen::Vector3d>& path) const {
    return testing::RoomSequence("room", testing::ConformanceRoom(), path, testing::SmallCamera());
  }
};

TEST_P(LocalizerConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(testing::BuiltinRegistries().localizers, GetParam());
}

// Started near the truth, every method stays within 0.2 m and 0.1 rad of it on exact sensors.
TEST_P(LocalizerConformanceTest, TracksFromAGoodInitialBelief) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const std::vector<Eigen::Vector3d> path = testing::ForwardPath();
  InMemoryFrameSource source = Sequence(path);
  const LocalizationRun run = RunLocalization(*m, source, Setup(path.front()));
  ASSERT_TRUE(run.begin.ok()) << run.begin.message();
  ASSERT_TRUE(run.result.status.ok()) << run.result.status.message();
  ASSERT_EQ(run.steps.size(), path.size());
  for (size_t i = 0; i < path.size(); ++i) {
    const LocalizationStepResult& s = run.steps[i];
    ASSERT_TRUE(s.status.ok()) << i << ": " << s.status.message();
    EXPECT_LT((s.pose.head<2>() - path[i].head<2>()).norm(), 0.2) << "frame " << i;
    EXPECT_LT(std::abs(std::remainder(s.pose.z() - path[i].z(), 2 * test_support::kPi)), 0.1) << "frame " << i;
    EXPECT_TRUE(s.covariance.allFinite());
    EXPECT_TRUE(s.covariance.isApprox(s.covariance.transpose()));
    EXPECT_GE(s.covariance.diagonal().minCoeff(), 0.0);
  }
}

TEST_P(LocalizerConformanceTest, BadInputGivesAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const std::vector<Eigen::Vector3d> path = testing::ForwardPath();
  InMemoryFrameSource source = Sequence(path);
  const SequenceFrame good = source.Frame(0).value();
  EXPECT_FALSE(m->Step(good).status.ok()) << "Step before Begin";
  EXPECT_FALSE(m->End().status.ok()) << "End before Begin";
  LocalizationSetup no_map = Setup(path.front());
  no_map.map = LocalizationMap();
  // p10_vo_only is dead reckoning: it uses no map, so an empty one is valid for it.
  if (GetParam() != "p10_vo_only") EXPECT_FALSE(m->Begin(no_map).ok());
  LocalizationSetup nan_belief = Setup(path.front());
  nan_belief.initial.mean.x() = std::nan("");
  EXPECT_FALSE(m->Begin(nan_belief).ok());
  LocalizationSetup not_psd = Setup(path.front());
  not_psd.initial.covariance(0, 0) = -1.0;
  EXPECT_FALSE(m->Begin(not_psd).ok());
  ASSERT_TRUE(m->Begin(Setup(path.front())).ok());
  // Every method needs odometry and a range sensor (the laser or the depth image).
  SequenceFrame no_range = good;
  no_range.laser.reset();
  no_range.depth = DepthImage();
  SequenceFrame empty_range = good;
  empty_range.laser->ranges.clear();
  empty_range.depth = DepthImage();
  SequenceFrame no_odometry = good;
  no_odometry.odometry.reset();
  for (const SequenceFrame& bad : {no_range, empty_range, no_odometry}) {
    const LocalizationStepResult r = m->Step(bad);
    EXPECT_FALSE(r.status.ok());
    EXPECT_TRUE(r.pose.allFinite()) << "the belief before the frame";
  }
  EXPECT_TRUE(m->Step(good).status.ok()) << "bad frames do not poison the next one";
}

TEST_P(LocalizerConformanceTest, IsDeterministicForASeed) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  const std::vector<Eigen::Vector3d> path = testing::ForwardPath();
  InMemoryFrameSource source = Sequence(path);
  ExpectSameLocalizationRun(RunLocalization(*a, source, Setup(path.front())),
                            RunLocalization(*b, source, Setup(path.front())), "two instances");
  ExpectSameLocalizationRun(RunLocalization(*a, source, Setup(path.front())),
                            RunLocalization(*b, source, Setup(path.front())), "Begin again");
}

TEST_P(LocalizerConformanceTest, InterleavedInstancesMatchSeparateRuns) {
  const std::vector<Eigen::Vector3d> path_a = testing::ForwardPath(), path_b = testing::OtherPath();
  InMemoryFrameSource source_a = Sequence(path_a), source_b = Sequence(path_b);
  auto alone = Make();
  ASSERT_NE(alone, nullptr);
  const LocalizationRun a_alone = RunLocalization(*alone, source_a, Setup(path_a.front(), 3));
  const LocalizationRun b_alone = RunLocalization(*alone, source_b, Setup(path_b.front(), 4));
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  LocalizationRun ra, rb;
  ASSERT_TRUE(a->Begin(Setup(path_a.front(), 3)).ok());
  ASSERT_TRUE(b->Begin(Setup(path_b.front(), 4)).ok());
  for (size_t i = 0; i < source_a.size(); ++i) {
    ra.steps.push_back(a->Step(source_a.Frame(i).value()));
    rb.steps.push_back(b->Step(source_b.Frame(i).value()));
  }
  ExpectSameLocalizationRun(a_alone, ra, "a interleaved");
  ExpectSameLocalizationRun(b_alone, rb, "b interleaved");
}

INSTANTIATE_TEST_SUITE_P(AllLocalizers, LocalizerConformanceTest, ::testing::ValuesIn(LocalizerNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
