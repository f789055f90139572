// Pose errors against the formulas of bop_toolkit_lib/pose_error.py on fixtures small enough to compute
// by hand (the arithmetic is in the comments).
#include "experiments/evaluators/pose_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "datasets/core/rng.h"
#include "experiments/evaluators/nearest_neighbor.h"
#include "tests/support/test_support.h"

namespace perceptbench::evaluators {
namespace {

using test_support::kPi;

double Deg(double d) { return d * kPi / 180.0; }

Pose RotZ(double deg, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(Deg(deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

Pose Translation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// 4 points, 0.1 m from the origin: +x, +y, +z, -x.
ModelPoints FourPoints() { return {{0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}, {-0.1, 0, 0}}; }

// The 8 corners of a 0.2 x 0.1 x 0.04 m box centred at the origin (180-degree symmetric about z).
ModelPoints BoxCorners() {
  ModelPoints p;
  for (double x : {-0.1, 0.1})
    for (double y : {-0.05, 0.05})
      for (double z : {-0.02, 0.02}) p.emplace_back(x, y, z);
  return p;
}

// A cylinder's rims: radius 0.05 m, z = +-0.1 m, 36 points per rim every 10 degrees.
ModelPoints CylinderRims() {
  ModelPoints p;
  for (double z : {-0.1, 0.1})
    for (int k = 0; k < 36; ++k) p.emplace_back(0.05 * std::cos(Deg(10.0 * k)), 0.05 * std::sin(Deg(10.0 * k)), z);
  return p;
}

Symmetry ZAxisContinuous() {
  Symmetry s;
  s.kind = Symmetry::Kind::kContinuous;
  s.axis = Eigen::Vector3d::UnitZ();
  return s;
}

Symmetry ZAxis180() {
  Symmetry s;
  s.kind = Symmetry::Kind::kDiscrete;
  s.transform = RotZ(180).matrix();
  return s;
}

CameraIntrinsics TestCamera() {
  CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 500.0;
  K.cx = 320.0;
  K.cy = 240.0;
  return K;
}

TEST(PoseMetricsTest, RotationAndTranslationError) {
  EXPECT_NEAR(RotationErrorDeg(RotZ(30), Pose::Identity()), 30.0, 1e-9);
  EXPECT_NEAR(RotationErrorDeg(RotZ(-30), RotZ(15)), 45.0, 1e-9);
  EXPECT_NEAR(RotationErrorDeg(RotZ(180), Pose::Identity()), 180.0, 1e-6);
  // trace slightly above 3 from rounding: the clamp gives 0, not NaN.
  EXPECT_EQ(RotationErrorDeg(Eigen::Matrix3d::Identity() * (1.0 + 1e-12), Eigen::Matrix3d::Identity()), 0.0);
  // 3-4-5 triangle: ||(0.03, 0.04, 0)|| = 0.05 m.
  EXPECT_NEAR(TranslationError(Translation(0.03, 0.04, 1.0), Translation(0, 0, 1.0)), 0.05, 1e-15);
}

TEST(PoseMetricsTest, AddAdiMssdByHand) {
  // Estimate rotated 90 degrees about z, GT = identity. Posed estimate points:
  //   (0.1,0,0)->(0,0.1,0), (0,0.1,0)->(-0.1,0,0), (0,0,0.1) fixed, (-0.1,0,0)->(0,-0.1,0).
  // ADD: distances 0.1 sqrt2, 0.1 sqrt2, 0, 0.1 sqrt2 -> mean = 0.3 sqrt2 / 4.
  // ADI: GT (0.1,0,0) has nearest estimate point at 0.1 sqrt2; the other three GT points coincide with an
  //      estimate point -> mean = 0.1 sqrt2 / 4.
  // MSSD (no symmetry): max = 0.1 sqrt2.
  const ModelPoints pts = FourPoints();
  const Pose est = RotZ(90), gt = Pose::Identity();
  EXPECT_NEAR(Add(est, gt, pts), 0.3 * std::sqrt(2.0) / 4.0, 1e-12);
  EXPECT_NEAR(Adi(est, gt, pts), 0.1 * std::sqrt(2.0) / 4.0, 1e-12);
  EXPECT_NEAR(Mssd(est, gt, pts, {}), 0.1 * std::sqrt(2.0), 1e-12);
  // A pure translation offset d moves every point by |d|: ADD = MSSD = |d| = 0.05.
  EXPECT_NEAR(Add(Translation(0.03, 0.04, 0), gt, pts), 0.05, 1e-12);
  EXPECT_NEAR(Mssd(Translation(0.03, 0.04, 0), gt, pts, {}), 0.05, 1e-12);
}

TEST(PoseMetricsTest, DiscreteSymmetryMakesMssdZeroButNotAdd) {
  // Box rotated 180 degrees about z: corner (x, y, z) -> (-x, -y, z), distance sqrt(0.2^2 + 0.1^2) for every
  // corner, so ADD = MSSD without symmetries = sqrt(0.05) = 0.2236068; with the symmetry MSSD = 0.
  const ModelPoints pts = BoxCorners();
  const Result<SymmetryTransforms> syms = SymmetryTransformations({ZAxis180()});
  ASSERT_TRUE(syms.ok()) << syms.status().message();
  ASSERT_EQ(syms->size(), 2u);  // identity + the 180-degree turn
  EXPECT_TRUE(syms->front().isApprox(Eigen::Isometry3d::Identity()));
  const Pose gt = Translation(0, 0, 0.8), est = gt * RotZ(180);
  EXPECT_NEAR(Add(est, gt, pts), std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(Mssd(est, gt, pts, {}), std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(Mssd(est, gt, pts, *syms), 0.0, 1e-12);
  EXPECT_NEAR(Adi(est, gt, pts), 0.0, 1e-12);  // the turned box occupies the same corners
}

TEST(PoseMetricsTest, CylinderContinuousSymmetryMakesMssdZeroForARotationAboutItsAxis) {
  const ModelPoints pts = CylinderRims();
  const Result<SymmetryTransforms> syms = SymmetryTransformations({ZAxisContinuous()});
  ASSERT_TRUE(syms.ok());
  // n = ceil(pi / 0.01) = ceil(314.159...) = 315 steps of 360/315 = 1.142857 degrees.
  ASSERT_EQ(syms->size(), 315u);
  const Pose gt = Translation(0.05, -0.02, 0.9);
  // Rotation by exactly 5 steps (5 * 360 / 315 degrees): one symmetry transform matches it, MSSD = 0.
  const Pose on_grid = gt * RotZ(5 * 360.0 / 315.0);
  EXPECT_NEAR(Mssd(on_grid, gt, pts, *syms), 0.0, 1e-12);
  // 37 degrees: nearest discretised angle is 32 steps = 36.571429 degrees, 0.428571 degrees away; every rim
  // point moves by the chord 2 r sin(delta / 2) = 0.1 sin(0.2142857 deg) = 3.74e-4 m.
  const Pose off_grid = gt * RotZ(37.0);
  const double expected_mssd = 0.1 * std::sin(Deg(37.0 - 32 * 360.0 / 315.0) / 2.0);
  EXPECT_NEAR(Mssd(off_grid, gt, pts, *syms), expected_mssd, 1e-12);
  // BOP's guarantee: the discretisation error is at most max_sym_disc_step * diameter; the diameter of the
  // rims is sqrt(0.1^2 + 0.2^2).
  EXPECT_LE(Mssd(off_grid, gt, pts, *syms), kBopMaxSymDiscStep * std::sqrt(0.05));
  // ADD is not symmetry-aware: chord of 37 degrees at r = 0.05 -> 0.1 sin(18.5 deg) = 0.031730 m.
  EXPECT_NEAR(Add(off_grid, gt, pts), 0.1 * std::sin(Deg(18.5)), 1e-12);
  // ADI: the rims are sampled every 10 degrees, 37 mod 10 = 7, so each GT point is 3 degrees from the
  // nearest rotated sample: 0.1 sin(1.5 deg) = 0.0026177 m.
  EXPECT_NEAR(Adi(off_grid, gt, pts), 0.1 * std::sin(Deg(1.5)), 1e-12);
  // MSPD is symmetry-aware the same way.
  EXPECT_NEAR(Mspd(on_grid, gt, TestCamera(), pts, *syms), 0.0, 1e-9);
  EXPECT_GT(Mspd(on_grid, gt, TestCamera(), pts, {}), 1.0);
}

TEST(PoseMetricsTest, SymmetryTransformationsFollowBopMisc) {
  // Coarser step: ceil(pi / 0.1) = ceil(31.4159) = 32.
  EXPECT_EQ(SymmetryTransformations({ZAxisContinuous()}, 0.1)->size(), 32u);
  // One discrete and one continuous symmetry: (identity + 1) x 315 compositions.
  const Result<SymmetryTransforms> both = SymmetryTransformations({ZAxis180(), ZAxisContinuous()});
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(both->size(), 630u);
  // List order and composition as bop misc.py: for each discrete D (identity first), for each discretised
  // continuous C: C * D (R = R_c R_d, t = R_c t_d + t_c). Checked with a flip that has a translation, where
  // C * D and D * C differ.
  Symmetry flip;
  flip.transform = (Translation(0, 0, 0.1) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())).matrix();
  const Result<SymmetryTransforms> flip_cont = SymmetryTransformations({flip, ZAxisContinuous()}, 0.5);
  ASSERT_TRUE(flip_cont.ok());
  const int n = 7;  // ceil(pi / 0.5) = ceil(6.283) = 7
  ASSERT_EQ(flip_cont->size(), 2u * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d C(Eigen::AngleAxisd(i * 2.0 * kPi / n, Eigen::Vector3d::UnitZ()));
    EXPECT_TRUE((*flip_cont)[i].isApprox(C, 1e-12)) << i;
    const Eigen::Isometry3d expected = C * Eigen::Isometry3d(flip.transform);
    EXPECT_TRUE((*flip_cont)[n + i].isApprox(expected, 1e-12)) << i;
  }
  // No symmetries: just the identity.
  const Result<SymmetryTransforms> none = SymmetryTransformations({});
  ASSERT_TRUE(none.ok());
  ASSERT_EQ(none->size(), 1u);
  EXPECT_TRUE(none->front().isApprox(Eigen::Isometry3d::Identity()));
  // A continuous axis through an offset o: t = o - R o keeps every point of the axis fixed.
  Symmetry off_axis = ZAxisContinuous();
  off_axis.offset = Eigen::Vector3d(0.1, 0.0, 0.0);
  const Result<SymmetryTransforms> shifted = SymmetryTransformations({off_axis});
  ASSERT_TRUE(shifted.ok());
  for (const Eigen::Isometry3d& S : *shifted) {
    EXPECT_LT((S * Eigen::Vector3d(0.1, 0.0, 0.3) - Eigen::Vector3d(0.1, 0.0, 0.3)).norm(), 1e-12);
  }
}

TEST(PoseMetricsTest, SymmetryTransformationsRejectBadInput) {
  EXPECT_FALSE(SymmetryTransformations({ZAxisContinuous()}, 0.0).ok());
  EXPECT_FALSE(SymmetryTransformations({ZAxisContinuous()}, std::nan("")).ok());
  Symmetry zero_axis = ZAxisContinuous();
  zero_axis.axis = Eigen::Vector3d::Zero();
  EXPECT_FALSE(SymmetryTransformations({zero_axis}).ok());
  Symmetry scaled = ZAxis180();
  scaled.transform(0, 0) = 2.0;
  const Result<SymmetryTransforms> bad = SymmetryTransformations({ZAxisContinuous(), scaled});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("symmetries[1]"), std::string::npos);
}

TEST(PoseMetricsTest, MspdAndProjectionErrorByHand) {
  const CameraIntrinsics K = TestCamera();  // fx = fy = 500, cx = 320, cy = 240
  const ModelPoints pts = {{0.1, 0, 0}, {-0.1, 0, 0}, {0, 0, 0}};
  // Shift of 1 cm in x at 1 m: every point moves 500 * 0.01 / 1 = 5 px.
  EXPECT_NEAR(Mspd(Translation(0.01, 0, 1), Translation(0, 0, 1), K, pts, {}), 5.0, 1e-9);
  EXPECT_NEAR(ProjectionError(Translation(0.01, 0, 1), Translation(0, 0, 1), K, pts), 5.0, 1e-9);
  // Depth 2 m vs 1 m: (0.1, 0, 0) projects to u = 320 + 500 * 0.1 / 2 = 345 vs 370 -> 25 px; (-0.1,0,0)
  // likewise 25 px; the centre stays at 320 -> MSPD = max = 25, mean projection error = 50 / 3.
  EXPECT_NEAR(Mspd(Translation(0, 0, 2), Translation(0, 0, 1), K, pts, {}), 25.0, 1e-9);
  EXPECT_NEAR(ProjectionError(Translation(0, 0, 2), Translation(0, 0, 1), K, pts), 50.0 / 3.0, 1e-9);
}

TEST(PoseMetricsTest, EmptyPointsAndNonFinitePosesGiveNaN) {
  const Pose I = Pose::Identity();
  EXPECT_TRUE(std::isnan(Add(I, I, {})));
  EXPECT_TRUE(std::isnan(Adi(I, I, {})));
  EXPECT_TRUE(std::isnan(Mssd(I, I, {}, {})));
  EXPECT_TRUE(std::isnan(Mspd(I, I, TestCamera(), {}, {})));
  EXPECT_TRUE(std::isnan(ProjectionError(I, I, TestCamera(), {})));
  Pose bad = Translation(0, 0, 1);
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  const ModelPoints pts = FourPoints();
  EXPECT_TRUE(std::isnan(Add(bad, I, pts)));
  EXPECT_TRUE(std::isnan(Adi(bad, I, pts)));
  EXPECT_TRUE(std::isnan(Mssd(bad, I, pts, {})));
  EXPECT_TRUE(std::isnan(Mspd(bad, Translation(0, 0, 1), TestCamera(), pts, {})));
  EXPECT_TRUE(std::isnan(RotationErrorDeg(Eigen::Matrix3d::Constant(std::nan("")), Eigen::Matrix3d::Identity())));
}

TEST(PoseMetricsTest, AdiMatchesBruteForceOnRandomPoints) {
  Rng rng(StreamSeed(7, "adi_brute_force", "points"));
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  ModelPoints pts(600);
  for (auto& p : pts) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  const Pose gt = Translation(0, 0, 1), est = Translation(0.004, -0.002, 1.003) * RotZ(7.0);
  double brute = 0.0;
  for (const auto& x : pts) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& y : pts) best = std::min(best, (gt * x - est * y).norm());
    brute += best;
  }
  brute /= pts.size();
  EXPECT_NEAR(Adi(est, gt, pts), brute, 1e-15);
}

}  // namespace
}  // namespace perceptbench::evaluators
