#include "experiments/evaluators/nearest_neighbor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "datasets/core/rng.h"

namespace perceptbench::evaluators {
namespace {

std::pair<int, double> BruteForce(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& q) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < pts.size(); ++i) {
    const double d = (pts[i] - q).norm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return {best, best_d};
}

TEST(NearestNeighborTest, MatchesBruteForceOnSurfaceAndVolumeClouds) {
  Rng rng(StreamSeed(11, "nearest_neighbor", "clouds"));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  // A sphere surface (the typical model-point case), a filled box, and a flat sheet.
  std::vector<std::vector<Eigen::Vector3d>> clouds(3);
  for (int i = 0; i < 2000; ++i) {
    clouds[0].push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * 0.1);
    clouds[1].emplace_back(u(rng), 0.2 * u(rng), 0.05 * u(rng));
    clouds[2].emplace_back(u(rng), u(rng), 0.0);
  }
  for (const auto& cloud : clouds) {
    const NearestNeighborIndex index(cloud);
    ASSERT_EQ(index.size(), cloud.size());
    for (int k = 0; k < 300; ++k) {
      // Queries near, inside and far outside the cloud's bounding box.
      const double scale = k % 3 == 0 ? 0.1 : (k % 3 == 1 ? 1.0 : 10.0);
      const Eigen::Vector3d q(scale * u(rng), scale * u(rng), scale * u(rng));
      const auto [expected_index, expected_d] = BruteForce(cloud, q);
      double d = -1.0;
      const int i = index.Nearest(q, &d);
      EXPECT_DOUBLE_EQ(d, expected_d);
      EXPECT_DOUBLE_EQ((cloud[i] - q).norm(), expected_d);
      if (i != expected_index) {
        EXPECT_DOUBLE_EQ((cloud[expected_index] - q).norm(), d);  // an exact tie
      }
    }
  }
}

// ADI on a wrong pose: every query is the model surface moved far away (a half-turn and 0.5 m), the case a
// grid index answers by visiting every cell. The kd-tree's answers equal brute force.
TEST(NearestNeighborTest, FarQueriesOfAWrongPoseMatchBruteForce) {
  Rng rng(StreamSeed(11, "nearest_neighbor", "wrong_pose"));
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> model;
  for (int i = 0; i < 3000; ++i) model.push_back(Eigen::Vector3d(g(rng), 0.5 * g(rng), 0.2 * g(rng)).normalized() * 0.08);
  const NearestNeighborIndex index(model);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(3.14159265358979323846, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d t(0.5, -0.2, 0.3);
  for (const Eigen::Vector3d& p : model) {
    const Eigen::Vector3d q = R * p + t;
    const auto [expected_index, expected_d] = BruteForce(model, q);
    double d = -1.0;
    const int i = index.Nearest(q, &d);
    ASSERT_GE(i, 0);
    EXPECT_DOUBLE_EQ(d, expected_d);
    if (i != expected_index) EXPECT_DOUBLE_EQ((model[expected_index] - q).norm(), d);  // an exact tie
  }
}

TEST(NearestNeighborTest, DegenerateSets) {
  const NearestNeighborIndex empty({});
  double d = 0.0;
  EXPECT_EQ(empty.Nearest(Eigen::Vector3d::Zero(), &d), -1);
  EXPECT_TRUE(std::isinf(d));
  // All points identical: one cell.
  const NearestNeighborIndex same({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
  EXPECT_DOUBLE_EQ(same.NearestDistance({1, 2, 4}), 1.0);
  // Non-finite query: -1 and NaN, no crash.
  EXPECT_EQ(same.Nearest({std::nan(""), 0, 0}, &d), -1);
  EXPECT_TRUE(std::isnan(d));
  // Collinear points: a 1D grid.
  const NearestNeighborIndex line({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {10, 0, 0}});
  EXPECT_EQ(line.Nearest({7, 0, 0}), 3);
  EXPECT_DOUBLE_EQ(line.NearestDistance({1.2, 3, 4}), std::sqrt(0.04 + 25.0));
}

}  // namespace
}  // namespace perceptbench::evaluators
