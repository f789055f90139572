// mcl_likelihood_field and its likelihood field, on the analytic box room (sequence_conformance_data.h).
#include "methods/baselines/mcl/mcl_localizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "datasets/core/rng.h"
#include "datasets/trajectories/odometry_model.h"
#include "methods/api/sequence_runs.h"
#include "methods/baselines/mcl/likelihood_field.h"
#include "tests/methods/conformance/sequence_conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

// Brute force over a random 23 x 17 grid: the exact transform matches the nearest occupied centre.
TEST(LikelihoodFieldTest, MatchesBruteForceNearestOccupiedCell) {
  worlds::OccupancyGrid grid;
  grid.resolution_m = 0.1;
  grid.origin = Eigen::Vector2d(-1.0, 2.0);
  grid.width = 23;
  grid.height = 17;
  Rng rng(5);
  std::uniform_int_distribution<int> pick(0, 9);
  for (int i = 0; i < grid.width * grid.height; ++i) {
    const int r = pick(rng);
    grid.cells.push_back(r == 0 ? worlds::OccupancyGrid::kOccupied : r == 1 ? worlds::OccupancyGrid::kUnknown
                                                                          : worlds::OccupancyGrid::kFree);
  }
  const double max_d = 0.35;
  const LikelihoodField field(grid, max_d);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      double best = std::numeric_limits<double>::infinity();
      for (int jy = 0; jy < grid.height; ++jy) {
        for (int jx = 0; jx < grid.width; ++jx) {
          if (grid.at(jx, jy) == worlds::OccupancyGrid::kOccupied) best = std::min(best, std::hypot(ix - jx, iy - jy) * 0.1);
        }
      }
      const double expected = grid.at(ix, iy) == worlds::OccupancyGrid::kUnknown ? max_d : std::min(best, max_d);
      EXPECT_NEAR(field.DistanceAt(grid.CellCentre(ix, iy)), expected, 1e-6) << ix << ", " << iy;
    }
  }
  EXPECT_EQ(field.DistanceAt(Eigen::Vector2d(-5.0, 0.0)), max_d) << "off the grid";
}

// The frames of a drive around a 0.8 m circle in the room with odometry from the motion model
// (alphas 0.2, as the filter assumes).
InMemoryFrameSource CircleDrive(size_t frames) {
  const std::vector<Eigen::Vector3d> path = testing::DrivePath({3.0, 0.7, 0.0}, frames, 0.1, 0.125);
  InMemoryFrameSource exact = testing::RoomSequence("circle", testing::ConformanceRoom(), path, testing::SmallCamera());
  Trajectory base;
  for (size_t i = 0; i < path.size(); ++i) base.push_back(StampedPose::FromPose(0.1 * i, testing::BasePose(path[i])));
  const Trajectory odometry = SimulateOdometry(base, OdometryNoiseParams(), 11, /*forward_is_z=*/false);
  std::vector<SequenceFrame> noisy;
  for (size_t i = 0; i < path.size(); ++i) {
    noisy.push_back(exact.Frame(i).value());
    noisy.back().odometry = odometry[i].pose();
  }
  return InMemoryFrameSource("circle", std::move(noisy), exact.GroundTruth());
}

LocalizationSetup GlobalStart(uint64_t seed) {
  LocalizationSetup setup;
  setup.map.grid = std::make_shared<const worlds::OccupancyGrid>(testing::RoomGrid(testing::ConformanceRoom()));
  setup.initial = PoseBelief::Global();
  setup.seed = seed;
  return setup;
}

// From a global start (particles over the whole room, any heading) the filter converges within 40
// frames (4 m, about 20 measurement updates) to within 0.2 m and 0.1 rad of the true pose, for each
// of five seeds.
TEST(MclLocalizerTest, ConvergesFromAGlobalStart) {
  const std::vector<Eigen::Vector3d> path = testing::DrivePath({3.0, 0.7, 0.0}, 40, 0.1, 0.125);
  InMemoryFrameSource source = CircleDrive(40);
  for (uint64_t seed = 21; seed <= 25; ++seed) {
    MclLocalizer mcl{MclParams()};
    const LocalizationRun run = RunLocalization(mcl, source, GlobalStart(seed));
    ASSERT_TRUE(run.begin.ok()) << run.begin.message();
    ASSERT_EQ(run.steps.size(), 40u);
    const LocalizationStepResult& last = run.steps.back();
    ASSERT_TRUE(last.status.ok()) << last.status.message();
    std::printf("[ measured ] seed %d: effective particles after updates 1-3: ", int(seed));
    int shown = 0;
    for (const auto& step : run.steps) {
      for (const auto& [key, value] : step.diagnostics) {
        if (key == "effective_particles" && shown < 3 && value < MclParams().particles) {
          std::printf("%.1f ", value);
          ++shown;
        }
      }
    }
    std::printf("of %d\n", MclParams().particles);
    RecordProperty("seed_" + std::to_string(seed) + "_error_m",
                   std::to_string((last.pose.head<2>() - path.back().head<2>()).norm()));
    EXPECT_LT((last.pose.head<2>() - path.back().head<2>()).norm(), 0.2)
        << "seed " << seed << ": estimate " << last.pose.transpose() << " true " << path.back().transpose();
    EXPECT_LT(std::abs(std::remainder(last.pose.z() - path.back().z(), 2 * test_support::kPi)), 0.1) << "seed " << seed;
    EXPECT_LT(last.covariance.block(0, 0, 2, 2).trace(), 0.05) << "seed " << seed;
  }
}

// A global start spreads the particles uniformly over the free cells: with a measurement model that
// tells nothing (z_hit = 0) the first estimate is the free area's centroid and covariance: over the
// grid's 9096 free cells (the room without the box footprints, uniform within each cell) the centroid
// is (2.99, 1.94) and the variances 3.08 and 1.34 m^2; the heading is uniform (variance pi^2 / 3).
TEST(MclLocalizerTest, AGlobalStartCoversTheFreeSpace) {
  MclParams params;
  params.z_hit = 0.0;
  params.z_random = 1.0;
  MclLocalizer mcl(params);
  InMemoryFrameSource source = CircleDrive(1);
  const LocalizationRun run = RunLocalization(mcl, source, GlobalStart(3));
  ASSERT_EQ(run.steps.size(), 1u);
  const LocalizationStepResult& s = run.steps[0];
  EXPECT_NEAR(s.pose.x(), 2.99, 0.1);
  EXPECT_NEAR(s.pose.y(), 1.94, 0.1);
  EXPECT_NEAR(s.covariance(0, 0), 3.08, 0.15);
  EXPECT_NEAR(s.covariance(1, 1), 1.34, 0.08);
  EXPECT_NEAR(s.covariance(2, 2), test_support::kPi * test_support::kPi / 3.0, 0.3) << "uniform heading";
}

TEST(MclLocalizerTest, MeasurementRunsOnlyAfterEnoughMotion) {
  InMemoryFrameSource source = testing::RoomSequence("straight", testing::ConformanceRoom(),
                                                     testing::DrivePath({1.0, 1.0, 0.0}, 6, 0.15, 0.0),
                                                     testing::SmallCamera());
  LocalizationSetup setup;
  setup.map.grid = std::make_shared<const worlds::OccupancyGrid>(testing::RoomGrid(testing::ConformanceRoom()));
  setup.initial = PoseBelief::Global();
  MclParams params;
  params.particles = 200;
  MclLocalizer mcl(params);
  const LocalizationRun run = RunLocalization(mcl, source, setup);
  ASSERT_EQ(run.steps.size(), 6u);
  std::vector<double> updated;
  for (const auto& s : run.steps) {
    for (const auto& [key, value] : s.diagnostics) {
      if (key == "updated") updated.push_back(value);
    }
  }
  // 0.15 m per frame (exact odometry) against the 0.2 m gate: the first frame, then every second one.
  EXPECT_EQ(updated, (std::vector<double>{1, 0, 1, 0, 1, 0}));
}

TEST(MclLocalizerTest, ParamsAreValidatedByName) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"particles", 0}, {"sigma_hit_m", -1.0}, {"z_hit", 2.0}}) {
    const auto made = MclLocalizer::Create(nlohmann::json{{key, value}});
    ASSERT_FALSE(made.ok()) << key;
    EXPECT_EQ(made.status().message().rfind(key, 0), 0u) << made.status().message();
  }
  const auto nested = MclLocalizer::Create(nlohmann::json{{"motion", {{"alpha3", -1.0}}}});
  ASSERT_FALSE(nested.ok());
  EXPECT_EQ(nested.status().message().rfind("motion.alpha3", 0), 0u) << nested.status().message();
}

}  // namespace
}  // namespace perceptbench
