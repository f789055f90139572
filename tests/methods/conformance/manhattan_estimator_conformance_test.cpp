// Conformance suite of the Manhattan-frame family: the same checks over every registered
// ManhattanEstimator, on exact grids of the analytic box room (manhattan_conformance_data.h).
#include <gtest/gtest.h>
#include <Eigen/LU>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/evaluators/manhattan_metrics.h"
#include "methods/p05_manhattan/register_p05.h"
#include "tests/methods/conformance/image_conformance_data.h"
#include "tests/methods/conformance/manhattan_conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

std::vector<std::string> ManhattanNames() { return p05::BuiltinManhattanRegistry().Names(); }

// The conformance camera mount (15 degrees down) at (1.5, 1.2) turned by `yaw_rad`, 64 x 48.
Pose ManhattanView(double yaw_rad) {
  return testing::BasePose(Eigen::Vector3d(1.5, 1.2, yaw_rad)) * testing::BaseToCamera();
}

class ManhattanConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<ManhattanEstimator> Make() const {
    auto m = p05::BuiltinManhattanRegistry().Create(GetParam(), nlohmann::json::object());
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
  OrientedGrid Grid(double yaw_rad) const {
    return testing::AnalyticRoomGrid(testing::ConformanceRoom(), testing::SmallCamera(), ManhattanView(yaw_rad));
  }
};

TEST_P(ManhattanConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(p05::BuiltinManhattanRegistry(), GetParam());
}

// Exact normals: the frame within 1 degree, and the labels of the exact faces, given the true
// rotation as the previous frame's (so both name the axes alike).
TEST_P(ManhattanConformanceTest, RecoversTheRoomFrameAndLabelsFromExactNormals) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const Pose view = ManhattanView(0.3);
  const OrientedGrid grid = Grid(0.3);
  ManhattanPrior prior;
  prior.seed = 7;
  prior.previous_R_cam_world = testing::TrueRCamWorld(view);
  const ManhattanResult r = m->Estimate(grid, prior);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_FALSE(r.times.stages.empty());
  EXPECT_NEAR(r.R_cam_world.determinant(), 1.0, 1e-9);
  EXPECT_TRUE((r.R_cam_world * r.R_cam_world.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  const ManhattanError e = ManhattanFrameError(testing::TrueRCamWorld(view), r.R_cam_world);
  EXPECT_LT(e.angle_deg, 1.0);
  EXPECT_EQ(e.symmetry, 0) << "the prior names the axes as the truth does";
  ASSERT_EQ(r.labels.size(), grid.size());
  const std::vector<ManhattanLabel> truth = testing::TrueLabels(grid, testing::TrueRCamWorld(view));
  size_t labelled = 0, same = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] == ManhattanLabel::kNone) continue;
    ++labelled;
    same += r.labels[i] == truth[i];
  }
  ASSERT_GT(labelled, grid.size() / 2);
  EXPECT_GE(double(same), 0.99 * double(labelled));
}

// Z follows the camera's up; through a full turn in 20-degree steps, each frame given the previous
// estimate, the axes keep their names (the same symmetry against the truth as in the first frame).
TEST_P(ManhattanConformanceTest, KeepsAxisNamesThroughATurnWithThePreviousEstimate) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  ManhattanPrior prior;
  int first_symmetry = -1;
  for (int step = 0; step <= 18; ++step) {
    const double yaw = step * 20.0 * test_support::kPi / 180.0;
    prior.seed = 100 + step;
    const ManhattanResult r = m->Estimate(Grid(yaw), prior);
    ASSERT_TRUE(r.status.ok()) << step << ": " << r.status.message();
    const Eigen::Matrix3d truth = testing::TrueRCamWorld(ManhattanView(yaw));
    EXPECT_GT(r.R_cam_world.col(2).dot(truth.col(2)), 0.99) << "Z is up at step " << step;
    const ManhattanError e = ManhattanFrameError(truth, r.R_cam_world);
    EXPECT_LT(e.angle_deg, 1.0) << step;
    if (step == 0) first_symmetry = e.symmetry;
    EXPECT_EQ(e.symmetry, first_symmetry) << "axes renamed at step " << step;
    prior.previous_R_cam_world = r.R_cam_world;
  }
}

TEST_P(ManhattanConformanceTest, IsDeterministicForOneSeed) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  const OrientedGrid grid = Grid(0.7);
  ManhattanPrior prior;
  prior.seed = 42;
  const ManhattanResult ra = a->Estimate(grid, prior);
  const ManhattanResult rb = b->Estimate(grid, prior);
  const ManhattanResult ra2 = a->Estimate(grid, prior);
  ASSERT_TRUE(ra.status.ok()) << ra.status.message();
  EXPECT_EQ(ra.R_cam_world, rb.R_cam_world);
  EXPECT_EQ(ra.R_cam_world, ra2.R_cam_world);
  EXPECT_EQ(ra.labels, rb.labels);
}

TEST_P(ManhattanConformanceTest, BadGridsGiveAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const OrientedGrid good = Grid(0.0);
  OrientedGrid empty;
  OrientedGrid short_normals = good;
  short_normals.normals.pop_back();
  OrientedGrid no_normals = good;
  for (auto& n : no_normals.normals) n = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  for (const OrientedGrid& bad : {empty, short_normals, no_normals}) {
    const ManhattanResult r = m->Estimate(bad, {});
    EXPECT_FALSE(r.status.ok());
    EXPECT_FALSE(r.status.message().empty());
    EXPECT_TRUE(r.labels.empty());
  }
  ManhattanPrior zero_up;
  zero_up.up_camera = Eigen::Vector3d::Zero();
  EXPECT_FALSE(m->Estimate(good, zero_up).status.ok());
  EXPECT_TRUE(m->Estimate(good, {}).status.ok()) << "a bad grid does not poison the next call";
}

INSTANTIATE_TEST_SUITE_P(AllManhattanEstimators, ManhattanConformanceTest, ::testing::ValuesIn(ManhattanNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
