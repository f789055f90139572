#include "methods/p10_rgbd_mcl/p10_localizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "methods/api/sequence_runs.h"
#include "tests/methods/conformance/sequence_conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench::p10 {
namespace {

// The walls, floor and ceiling of a 6 x 4 x 2.5 m room, no clutter: infinite planes (the default
// reading of Eq. 9) of box faces would cut through the whole room.
const testing::BoxRoom& EmptyRoom() {
  static const testing::BoxRoom room{Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 2.5)), {}};
  return room;
}

LocalizationSetup OracleSetup(const Eigen::Vector3d& start, uint64_t seed, double sigma_m = 0.1) {
  LocalizationSetup setup;
  setup.map.planes = std::make_shared<const Mesh>(testing::RoomPlanesMesh(EmptyRoom()));
  const Eigen::Vector3d sigma(sigma_m, sigma_m, 0.05);
  setup.initial = PoseBelief::Gaussian(start, sigma.cwiseAbs2().asDiagonal());
  setup.seed = seed;
  return setup;
}

// 30 frames (3 s) through the conformance room: 0.1 m a frame, turning 0.04 rad a frame.
std::vector<Eigen::Vector3d> LoopPath() { return testing::DrivePath({1.2, 1.0, 0.3}, 30, 0.1, 0.04); }

// The exact planar map of the room and exact VO (the frames' odometry is the truth): the paper's
// filter with its defaults stays within 0.1 m of the truth on every frame.
TEST(P10Localizer, OracleMapAndNoiseFreeVoTrackWithin10cm) {
  const std::vector<Eigen::Vector3d> path = LoopPath();
  InMemoryFrameSource source = testing::RoomSequence("loop", EmptyRoom(), path, testing::SmallCamera());
  P10MclLocalizer m(P10MclParams(), P10MclLocalizer::Variant::kPlanes);
  const LocalizationRun run = RunLocalization(m, source, OracleSetup(path.front(), 11));
  ASSERT_TRUE(run.begin.ok()) << run.begin.message();
  ASSERT_EQ(run.steps.size(), path.size());
  for (size_t i = 0; i < path.size(); ++i) {
    ASSERT_TRUE(run.steps[i].status.ok()) << run.steps[i].status.message();
    EXPECT_LT((run.steps[i].pose.head<2>() - path[i].head<2>()).norm(), 0.1) << "frame " << i;
  }
}

double Diagnostic(const LocalizationStepResult& s, const std::string& key) {
  for (const auto& [k, v] : s.diagnostics) {
    if (k == key) return v;
  }
  ADD_FAILURE() << "no diagnostic " << key;
  return 0.0;
}

// Residual resampling runs exactly on the frames whose ESS / N fell below 0.5 (a 0.5 m initial
// spread makes the likelihood tell the particles apart); a VO outage frame is propagated by Eq. 8
// and flagged.
TEST(P10Localizer, ResamplesBelowHalfTheParticlesAndFlagsOutages) {
  const std::vector<Eigen::Vector3d> path = LoopPath();
  InMemoryFrameSource source = testing::RoomSequence("loop", EmptyRoom(), path, testing::SmallCamera());
  P10MclLocalizer m(P10MclParams(), P10MclLocalizer::Variant::kPlanes);
  ASSERT_TRUE(m.Begin(OracleSetup(path.front(), 5, /*sigma_m=*/0.5)).ok());
  int resampled = 0, kept = 0;
  for (size_t i = 0; i < source.size(); ++i) {
    SequenceFrame f = source.Frame(i).value();
    if (i == 12 || i == 13) {
      f.odometry_outage = true;
      f.odometry = source.Frame(11).value().odometry;  // the odometer repeats its last reading
    }
    const LocalizationStepResult s = m.Step(f);
    ASSERT_TRUE(s.status.ok()) << s.status.message();
    EXPECT_EQ(Diagnostic(s, "vo_outage"), (i == 12 || i == 13) ? 1.0 : 0.0);
    EXPECT_GT(Diagnostic(s, "points"), 100.0) << "the 16 x 12 grid, most pixels valid";
    const bool low = Diagnostic(s, "effective_particles") / 150.0 < 0.5;
    EXPECT_EQ(Diagnostic(s, "resampled"), low ? 1.0 : 0.0) << "frame " << i;
    (low ? resampled : kept) += 1;
  }
  EXPECT_GT(resampled, 0);
  EXPECT_GT(kept, 0);
}

// Trials on different threads give the rows of the same trials run one after the other.
TEST(P10Localizer, SameRunsOnAnyThread) {
  const std::vector<Eigen::Vector3d> path = LoopPath();
  auto run_one = [&](uint64_t seed) {
    InMemoryFrameSource source = testing::RoomSequence("loop", EmptyRoom(), path, testing::SmallCamera());
    P10MclLocalizer m(P10MclParams(), P10MclLocalizer::Variant::kPlanes);
    return RunLocalization(m, source, OracleSetup(path.front(), seed));
  };
  const LocalizationRun a = run_one(1), b = run_one(2);
  LocalizationRun ta, tb;
  std::thread t1([&] { ta = run_one(1); });
  std::thread t2([&] { tb = run_one(2); });
  t1.join();
  t2.join();
  ASSERT_EQ(a.steps.size(), ta.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].pose, ta.steps[i].pose);
    EXPECT_EQ(b.steps[i].pose, tb.steps[i].pose);
  }
  EXPECT_NE(a.steps.back().pose, b.steps.back().pose) << "different seeds, different draws";
}

TEST(P10Localizer, BadParamsAreErrorsNamingTheField) {
  auto bad = [](const nlohmann::json& j) { return P10MclLocalizer::CreatePlanes(j).status().message(); };
  EXPECT_NE(bad({{"particles", 0}}).find("particles"), std::string::npos);
  EXPECT_NE(bad({{"likelihood", {{"sigma_r2", 0.0}}}}).find("likelihood.sigma_r2"), std::string::npos);
  EXPECT_NE(bad({{"likelihood", {{"beta", 1.5}}}}).find("likelihood.beta"), std::string::npos);
  EXPECT_NE(bad({{"motion", {{"sigma2_x", -1.0}}}}).find("motion.sigma2_x"), std::string::npos);
}

// The floor fit recovers the mount's height and pitch from the depth of a level camera pose.
TEST(P10Localizer, FloorFitRecoversTheMount) {
  const CameraIntrinsics k = testing::SmallCamera();
  const Pose T_world_camera = testing::BasePose({1.5, 1.2, 0.2}) * testing::BaseToCamera();
  const DepthImage depth = testing::RoomDepth(testing::ConformanceRoom(), k, T_world_camera);
  P10MclParams p;
  p.floor_pixel_stride = 2;
  p.floor_min_inliers = 20;
  Pose tilted = testing::BaseToCamera();
  tilted.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()).toRotationMatrix() * tilted.linear();
  tilted.translation().z() += 0.04;
  bool found = false;
  const Pose level = LevelFromCamera(depth, k, tilted, p, &found);
  ASSERT_TRUE(found);
  const Pose truth = testing::BaseToCamera();
  EXPECT_NEAR(level.translation().z(), truth.translation().z(), 0.01);
  const Eigen::Vector3d optical = level.linear().col(2), truth_optical = truth.linear().col(2);
  EXPECT_NEAR(optical.z(), truth_optical.z(), 0.005) << "pitch";
}

}  // namespace
}  // namespace perceptbench::p10
