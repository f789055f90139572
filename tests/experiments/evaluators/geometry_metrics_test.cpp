#include "experiments/evaluators/geometry_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace perceptbench::evaluators {
namespace {

using Points = std::vector<Eigen::Vector3d>;

TEST(GeometryMetricsTest, PointSetDistancesByHand) {
  // A = {0, 1}, B = {0, 1, 3} on the x axis.
  // A -> B: 0, 0 (mean 0, max 0). B -> A: 0, 0, 2 (mean 2/3, rms sqrt(4/3), max 2).
  // Chamfer (mean of the two directed means) = (0 + 2/3) / 2 = 1/3; Hausdorff = max(0, 2) = 2.
  const Points a = {{0, 0, 0}, {1, 0, 0}};
  const Points b = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  const Result<PointSetDistances> d = ComputePointSetDistances(a, b);
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_EQ(d->count_a, 2u);
  EXPECT_EQ(d->count_b, 3u);
  EXPECT_DOUBLE_EQ(d->mean_a_to_b, 0.0);
  EXPECT_DOUBLE_EQ(d->mean_b_to_a, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(d->rms_b_to_a, std::sqrt(4.0 / 3.0));
  EXPECT_DOUBLE_EQ(d->max_a_to_b, 0.0);
  EXPECT_DOUBLE_EQ(d->max_b_to_a, 2.0);
  EXPECT_DOUBLE_EQ(d->chamfer, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(d->hausdorff, 2.0);
  EXPECT_DOUBLE_EQ(*ChamferDistance(a, b), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(*ChamferDistance(b, a), 1.0 / 3.0);  // symmetric
  EXPECT_DOUBLE_EQ(*HausdorffDistance(b, a), 2.0);
}

TEST(GeometryMetricsTest, PointSetDistancesRejectEmptyAndNonFinite) {
  EXPECT_FALSE(ComputePointSetDistances({}, {{0, 0, 0}}).ok());
  EXPECT_FALSE(ChamferDistance({{0, 0, 0}}, {}).ok());
  const Result<double> nan = HausdorffDistance({{0, 0, 0}, {std::nan(""), 0, 0}}, {{0, 0, 0}});
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.status().message().find("a[1]"), std::string::npos);
}

TEST(GeometryMetricsTest, RmsCorrespondenceError) {
  // Residuals 5 (3-4-5) and 0 -> sqrt((25 + 0) / 2) = sqrt(12.5).
  EXPECT_DOUBLE_EQ(*RmsCorrespondenceError({{0, 0, 0}, {1, 1, 1}}, {{3, 4, 0}, {1, 1, 1}}), std::sqrt(12.5));
  EXPECT_FALSE(RmsCorrespondenceError({{0, 0, 0}}, {}).ok());
  EXPECT_TRUE(std::isnan(*RmsCorrespondenceError({}, {})));
}

Points SquareTrajectory() { return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 1, 0.5}}; }

TEST(GeometryMetricsTest, AteWithoutAlignmentByHand) {
  // Offsets along x of 0, 0.1, 0.2, 0.3, 0.4 m: RMSE = sqrt((0 + 0.01 + 0.04 + 0.09 + 0.16) / 5) = sqrt(0.06),
  // mean 0.2, median 0.2, max 0.4.
  const Points gt = SquareTrajectory();
  Points est = gt;
  for (size_t i = 0; i < est.size(); ++i) est[i].x() += 0.1 * i;
  const Result<TrajectoryError> e = AbsoluteTrajectoryError(est, gt, TrajectoryAlignment::kNone);
  ASSERT_TRUE(e.ok()) << e.status().message();
  EXPECT_EQ(e->count, 5u);
  EXPECT_NEAR(e->rmse, std::sqrt(0.06), 1e-12);
  EXPECT_NEAR(e->mean, 0.2, 1e-12);
  EXPECT_NEAR(e->median, 0.2, 1e-12);
  EXPECT_NEAR(e->max, 0.4, 1e-12);
  EXPECT_TRUE(e->alignment.isIdentity());
}

TEST(GeometryMetricsTest, AteAlignmentRemovesARigidOrSimilarityOffset) {
  const Points gt = SquareTrajectory();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.5, -1.0, 2.0);
  Points rigid, similar;
  for (const auto& p : gt) {
    rigid.push_back(R * p + t);
    similar.push_back(2.0 * (R * p) + t);
  }
  // Unaligned the error is large; rigid alignment (Horn) removes a rigid offset exactly.
  EXPECT_GT(AbsoluteTrajectoryError(rigid, gt, TrajectoryAlignment::kNone)->rmse, 0.5);
  const Result<TrajectoryError> r = AbsoluteTrajectoryError(rigid, gt, TrajectoryAlignment::kRigid);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_LT(r->rmse, 1e-9);
  EXPECT_NEAR(r->scale, 1.0, 1e-12);
  // Rigid alignment cannot undo a scale of 2; similarity alignment (Umeyama) can, with scale 1/2.
  EXPECT_GT(AbsoluteTrajectoryError(similar, gt, TrajectoryAlignment::kRigid)->rmse, 0.1);
  const Result<TrajectoryError> s = AbsoluteTrajectoryError(similar, gt, TrajectoryAlignment::kSimilarity);
  ASSERT_TRUE(s.ok());
  EXPECT_LT(s->rmse, 1e-9);
  EXPECT_NEAR(s->scale, 0.5, 1e-9);
}

TEST(GeometryMetricsTest, AteRejectsDegenerateInput) {
  const Points gt = SquareTrajectory();
  EXPECT_FALSE(AbsoluteTrajectoryError({}, {}, TrajectoryAlignment::kNone).ok());
  EXPECT_FALSE(AbsoluteTrajectoryError(gt, {gt[0]}, TrajectoryAlignment::kNone).ok());
  const Points two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(AbsoluteTrajectoryError(two, two, TrajectoryAlignment::kRigid).ok());
  const Points line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_FALSE(AbsoluteTrajectoryError(line, line, TrajectoryAlignment::kRigid).ok());
  EXPECT_TRUE(AbsoluteTrajectoryError(line, line, TrajectoryAlignment::kNone).ok());
  Points bad = gt;
  bad[2].z() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(AbsoluteTrajectoryError(bad, gt, TrajectoryAlignment::kNone).ok());
}

}  // namespace
}  // namespace perceptbench::evaluators
