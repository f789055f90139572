// methods/common/icp.h: every estimator recovers a known rigid transform of a
// synthetic cloud; the DOF-restricted LM warps leave their locked DOF exactly
// untouched; the iteration cap and too few correspondences are reported as
// such; the SVD path is pcl::IterativeClosestPoint as p01 set it up.
#include "methods/common/icp.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "methods/api/serial_kdtree.h"
#include "methods/p01_cvfh/p01_recognizer.h"

namespace perceptbench {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
constexpr double kIcpDeg = M_PI / 180.0;

/// 400 points uniform in a 20 cm cube around the origin (fixed seed): ~3 cm
/// apart, so a motion of a few millimetres keeps every nearest neighbour right.
Cloud::Ptr RandomCube() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  auto cloud = pcl::make_shared<Cloud>();
  for (int i = 0; i < 400; ++i)
    cloud->push_back(pcl::PointXYZ(u(rng), u(rng), u(rng)));
  return cloud;
}

/// Rotation roll (x), pitch (y), yaw (z), radians, then translation t (metres).
Eigen::Matrix4d Rigid(double roll, double pitch, double yaw,
                      const Eigen::Vector3d& t) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  T.block<3, 1>(0, 3) = t;
  return T;
}

/// A target and the source that T_true maps onto it exactly (source = T_true^-1
/// target).
struct Pair {
  IcpTarget target;
  Cloud::Ptr source;
};
Pair MakePair(const Eigen::Matrix4d& T_true) {
  Pair p;
  const Cloud::Ptr target = RandomCube();
  p.target.cloud = target;
  p.source = TransformedCloud(*target, T_true.inverse());
  return p;
}

/// Tight criteria: stops once a step moves less than 0.1 micrometre (the
/// rotation of a float step is either exactly 0 or above ~2e-4 rad, so 1e-4 rad
/// means "no rotation") or the MSE stops changing.
IcpCriteria Tight() {
  IcpCriteria c;
  c.max_iterations = 100;
  c.translation_epsilon_m = 1e-7;
  c.rotation_epsilon_rad = 1e-4;
  c.mse_relative_epsilon = 0.0;
  return c;
}

void ExpectRecovers(IcpEstimator estimator, const Eigen::Matrix4d& T_true) {
  const Pair p = MakePair(T_true);
  const IcpOutcome out = AlignIcp(*p.source, p.target, estimator, Tight());
  EXPECT_TRUE(out.converged) << IcpStopName(out.stop);
  EXPECT_EQ(out.stop, IcpStop::kConverged);
  EXPECT_GT(out.iterations, 0);
  EXPECT_GE(out.mse_m2, 0.0);
  EXPECT_LT(out.mse_m2, 1e-12);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(out.T_target_source(r, c), T_true(r, c), 1e-6)
          << r << "," << c;
  }
}

TEST(IcpTest, SvdPointToPointRecoversA6DofTransform) {
  ExpectRecovers(
      IcpEstimator::kSvdPointToPoint,
      Rigid(2 * kIcpDeg, -1.5 * kIcpDeg, 3 * kIcpDeg, {0.004, -0.003, 0.002}));
}

TEST(IcpTest, Lm6DofRecoversA6DofTransform) {
  ExpectRecovers(IcpEstimator::kLm6Dof, Rigid(2 * kIcpDeg, -1.5 * kIcpDeg, 3 * kIcpDeg,
                                              {0.004, -0.003, 0.002}));
}

TEST(IcpTest, LmXyzYawRecoversAnXyzYawTransform) {
  ExpectRecovers(IcpEstimator::kLmXyzYaw,
                 Rigid(0, 0, 3 * kIcpDeg, {0.004, -0.003, 0.002}));
}

TEST(IcpTest, LmXyYawRecoversAnXyYawTransform) {
  ExpectRecovers(IcpEstimator::kLmXyYaw,
                 Rigid(0, 0, 3 * kIcpDeg, {0.004, -0.003, 0.0}));
}

TEST(IcpTest, TheInitialGuessIsPartOfTheResult) {
  // A 40-degree yaw is out of reach from the identity; from a 38-degree guess
  // it is recovered.
  const Eigen::Matrix4d T_true = Rigid(0, 0, 40 * kIcpDeg, {0.004, -0.003, 0.0});
  const Pair p = MakePair(T_true);
  const IcpOutcome out = AlignIcp(*p.source, p.target, IcpEstimator::kLmXyYaw,
                                  Tight(), Rigid(0, 0, 38 * kIcpDeg, {0, 0, 0}));
  EXPECT_TRUE(out.converged);
  EXPECT_LT((out.T_target_source - T_true).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(IcpTest, LockedDofStayExactlyUntouched) {
  // The true motion has a roll, a pitch and a z offset the restricted warps
  // cannot represent.
  const Pair p =
      MakePair(Rigid(3 * kIcpDeg, 2 * kIcpDeg, 5 * kIcpDeg, {0.004, -0.003, 0.01}));
  const Eigen::Matrix4d guess = Rigid(0, 0, 1 * kIcpDeg, {0.001, 0.0, 0.0});
  for (const IcpEstimator estimator :
       {IcpEstimator::kLmXyYaw, IcpEstimator::kLmXyzYaw}) {
    const IcpOutcome out =
        AlignIcp(*p.source, p.target, estimator, Tight(), guess);
    const Eigen::Matrix4d& T = out.T_target_source;
    EXPECT_GT(out.iterations, 1);
    // Roll and pitch locked: the rotation's z row and column are those of the
    // identity.
    EXPECT_EQ(T(2, 0), 0.0);
    EXPECT_EQ(T(2, 1), 0.0);
    EXPECT_EQ(T(2, 2), 1.0);
    EXPECT_EQ(T(0, 2), 0.0);
    EXPECT_EQ(T(1, 2), 0.0);
    // x, y translation and yaw did move.
    EXPECT_NE(T(0, 3), guess(0, 3));
    EXPECT_NE(T(0, 1), guess(0, 1));
    if (estimator == IcpEstimator::kLmXyYaw) {
      EXPECT_EQ(T(2, 3), 0.0);  // z locked too
    } else {
      EXPECT_NE(T(2, 3), 0.0);  // z free
    }
  }
}

TEST(IcpTest, TheIterationCapIsNotConvergence) {
  const Pair p =
      MakePair(Rigid(2 * kIcpDeg, -1.5 * kIcpDeg, 3 * kIcpDeg, {0.004, -0.003, 0.002}));
  IcpCriteria one = Tight();
  one.max_iterations = 1;
  for (const IcpEstimator estimator :
       {IcpEstimator::kSvdPointToPoint, IcpEstimator::kLm6Dof,
        IcpEstimator::kLmXyzYaw, IcpEstimator::kLmXyYaw}) {
    const IcpOutcome out = AlignIcp(*p.source, p.target, estimator, one);
    EXPECT_FALSE(out.converged) << IcpStopName(out.stop);
    EXPECT_EQ(out.stop, IcpStop::kIterationCap);
    EXPECT_EQ(out.iterations, 1);
    EXPECT_FALSE(out.T_target_source.isIdentity());
  }
  IcpCriteria none = Tight();
  none.max_iterations = 0;
  const IcpOutcome out =
      AlignIcp(*p.source, p.target, IcpEstimator::kSvdPointToPoint, none);
  EXPECT_EQ(out.stop, IcpStop::kIterationCap);
  EXPECT_EQ(out.iterations, 0);
  EXPECT_TRUE(out.T_target_source.isIdentity());
}

TEST(IcpTest, TooFewCorrespondencesAreReported) {
  // Every pair is ~5 mm or more apart; a 1 micrometre gate keeps none.
  const Pair p = MakePair(Rigid(0, 0, 0, {0.005, 0.0, 0.0}));
  IcpCriteria gated = Tight();
  gated.max_correspondence_m = 1e-6;
  const Eigen::Matrix4d guess = Rigid(0, 0, 0, {0.0, 0.001, 0.0});
  for (const IcpEstimator estimator :
       {IcpEstimator::kSvdPointToPoint, IcpEstimator::kLm6Dof,
        IcpEstimator::kLmXyzYaw, IcpEstimator::kLmXyYaw}) {
    const IcpOutcome out =
        AlignIcp(*p.source, p.target, estimator, gated, guess);
    EXPECT_FALSE(out.converged);
    EXPECT_EQ(out.stop, IcpStop::kTooFewCorrespondences)
        << IcpStopName(out.stop);
    EXPECT_EQ(out.iterations, 0);
    EXPECT_EQ(out.mse_m2, -1.0);
    EXPECT_LT((out.T_target_source - guess).cwiseAbs().maxCoeff(),
              1e-7);  // float round trip (SVD)
  }
  const IcpOutcome empty =
      AlignIcp(Cloud(), p.target, IcpEstimator::kLm6Dof, Tight());
  EXPECT_EQ(empty.stop, IcpStop::kTooFewCorrespondences);
}

TEST(IcpTest, StopNames) {
  EXPECT_STREQ(IcpStopName(IcpStop::kConverged), "converged");
  EXPECT_STREQ(IcpStopName(IcpStop::kIterationCap), "iteration_cap");
  EXPECT_STREQ(IcpStopName(IcpStop::kTooFewCorrespondences),
               "too_few_correspondences");
  EXPECT_STREQ(IcpStopName(IcpStop::kNotFinite), "not_finite");
}

/// A noisy, partial target (every other point, 1 mm noise) so that ICP takes
/// several iterations.
Pair NoisyPair(const Eigen::Matrix4d& T_true) {
  Pair p = MakePair(T_true);
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.001f);
  auto target = pcl::make_shared<Cloud>();
  for (size_t i = 0; i < p.target.cloud->size(); i += 2) {
    const auto& q = (*p.target.cloud)[i];
    target->push_back(
        pcl::PointXYZ(q.x + noise(rng), q.y + noise(rng), q.z + noise(rng)));
  }
  p.target.cloud = target;
  return p;
}

TEST(IcpTest, SvdIsPclIcpAsP01SetsItUp) {
  // pcl::IterativeClosestPoint set by hand as p01 sets it (Sec. IV-B step 5)
  // against AlignIcp with P01IcpCriteria: the same float transform, bit for
  // bit, with a shared prebuilt SerialKdTree.
  p01::P01Params params;
  const IcpCriteria criteria = p01::P01IcpCriteria(params);
  EXPECT_EQ(
      std::cos(criteria.rotation_epsilon_rad),
      1.0 - params.icp_step_epsilon_m *
                params.icp_step_epsilon_m);  // PCL's implied rotation test
  for (const int iterations : {2, 20}) {
    params.icp_iterations = iterations;
    Pair p =
        NoisyPair(Rigid(4 * kIcpDeg, -3 * kIcpDeg, 6 * kIcpDeg, {0.008, -0.006, 0.004}));
    auto tree = std::make_shared<SerialKdTree<pcl::PointXYZ>>();
    tree->setInputCloud(p.target.cloud);
    p.target.tree = tree;
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
    icp.setInputSource(p.source);
    icp.setInputTarget(p.target.cloud);
    icp.setSearchMethodTarget(tree, /*force_no_recompute=*/true);
    icp.setMaximumIterations(params.icp_iterations);
    icp.setMaxCorrespondenceDistance(params.icp_max_correspondence_m);
    icp.setTransformationEpsilon(params.icp_step_epsilon_m *
                                 params.icp_step_epsilon_m);
    Cloud aligned;
    icp.align(aligned);
    const IcpOutcome out =
        AlignIcp(*p.source, p.target, IcpEstimator::kSvdPointToPoint,
                 p01::P01IcpCriteria(params));
    const Eigen::Matrix4f expected = icp.getFinalTransformation();
    EXPECT_FALSE(expected.isIdentity());
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c)
        EXPECT_EQ(static_cast<float>(out.T_target_source(r, c)),
                  expected(r, c));
    }
    using Criteria = pcl::registration::DefaultConvergenceCriteria<float>;
    const Criteria::ConvergenceState state =
        icp.getConvergeCriteria()->getConvergenceState();
    if (iterations == 2) {
      EXPECT_EQ(state, Criteria::CONVERGENCE_CRITERIA_ITERATIONS);
      EXPECT_TRUE(icp.hasConverged());  // PCL says converged at its cap ...
      EXPECT_EQ(out.stop, IcpStop::kIterationCap);  // ... the outcome does not
      EXPECT_FALSE(out.converged);
      EXPECT_EQ(out.iterations, 2);
    } else {
      EXPECT_EQ(out.stop, state == Criteria::CONVERGENCE_CRITERIA_ITERATIONS
                              ? IcpStop::kIterationCap
                              : IcpStop::kConverged);
    }
    EXPECT_GT(out.mse_m2, 0.0);
  }
}

}  // namespace
}  // namespace perceptbench
