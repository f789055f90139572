// Paper p03, Sec. IV: each alignment variant recovers a known yaw / offset; ICP 2D never moves z;
// Eq. 1 and Eq. 2 on hand-computed point sets; the Global PCA feature on a known cloud.
#include "methods/p03_lidar_templates/alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "methods/p03_lidar_templates/global_pca.h"
#include "tests/methods/p03_lidar_templates/p03_test_shapes.h"

namespace perceptbench::p03 {
namespace {

using testing::Apply;
using testing::CarLike;
using testing::YawOffset;

constexpr double kDeg = M_PI / 180.0;

Cloud::Ptr Share(const Cloud& c) { return pcl::make_shared<Cloud>(c); }

double YawOf(const Eigen::Matrix4d& T) { return std::atan2(T(1, 0), T(0, 0)); }

/// The template is a dense car (3 cm grid) centred at the origin; the test is a sparser sampling of
/// the same car (10 cm grid, not a subset of the template's points: identical grids lock ICP onto
/// wrong grid neighbours) moved by T_true^-1, so a perfect alignment returns T_template_test = T_true.
struct Case {
  Cloud::Ptr tmpl;
  Cloud::Ptr test;
  Eigen::Isometry3d T_true;
};

Case MakeCase(const Eigen::Isometry3d& T_true) {
  const Cloud dense = CarLike(0.03);
  const Eigen::Vector3d offset = PrealignOffset(dense, 0.0, Alignment::kIcp3d);  // centre it
  Case c;
  c.tmpl = Translated(dense, offset);
  c.T_true = T_true;
  c.test = Share(Apply(*Translated(CarLike(0.1), offset), T_true.inverse()));
  return c;
}

TEST(P03AlignmentTest, Icp2dRecoversYawAndXyOffset) {
  const Eigen::Isometry3d T_true = YawOffset(15 * kDeg, Eigen::Vector3d(0.3, -0.2, 0.0));
  const Case c = MakeCase(T_true);
  const AlignmentOutcome out = AlignToTemplate(*c.test, PointIndex(c.tmpl), Alignment::kIcp2d, IcpSettings{});
  EXPECT_NEAR(YawOf(out.T_template_test), 15 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(out.T_template_test(0, 3), 0.3, 0.02);
  EXPECT_NEAR(out.T_template_test(1, 3), -0.2, 0.02);
}

TEST(P03AlignmentTest, Icp2dLeavesZUntouched) {
  // A 0.25 m z offset that ICP 2D cannot and must not remove.
  const Case c = MakeCase(YawOffset(15 * kDeg, Eigen::Vector3d(0.3, -0.2, 0.0)));
  Cloud test_shifted = *c.test;
  for (auto& p : test_shifted) p.z += 0.25f;
  const AlignmentOutcome out = AlignToTemplate(test_shifted, PointIndex(c.tmpl), Alignment::kIcp2d, IcpSettings{});
  EXPECT_GT(out.iterations, 1);
  // The z row and column are exactly those of the identity.
  EXPECT_EQ(out.T_template_test(2, 0), 0.0);
  EXPECT_EQ(out.T_template_test(2, 1), 0.0);
  EXPECT_EQ(out.T_template_test(2, 2), 1.0);
  EXPECT_EQ(out.T_template_test(2, 3), 0.0);
  EXPECT_EQ(out.T_template_test(0, 2), 0.0);
  EXPECT_EQ(out.T_template_test(1, 2), 0.0);
  const Cloud::Ptr moved = TransformedCloud(test_shifted, out.T_template_test);
  for (size_t i = 0; i < moved->size(); ++i) ASSERT_EQ((*moved)[i].z, test_shifted[i].z) << i;
}

TEST(P03AlignmentTest, Icp2_5dRecoversYawAndXyzOffset) {
  const Eigen::Isometry3d T_true = YawOffset(-12 * kDeg, Eigen::Vector3d(0.25, 0.15, -0.2));
  const Case c = MakeCase(T_true);
  const AlignmentOutcome out = AlignToTemplate(*c.test, PointIndex(c.tmpl), Alignment::kIcp2_5d, IcpSettings{});
  EXPECT_NEAR(YawOf(out.T_template_test), -12 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(out.T_template_test(0, 3), 0.25, 0.02);
  EXPECT_NEAR(out.T_template_test(1, 3), 0.15, 0.02);
  EXPECT_NEAR(out.T_template_test(2, 3), -0.2, 0.02);
  // Still no roll / pitch.
  EXPECT_NEAR(out.T_template_test(2, 2), 1.0, 1e-12);
}

TEST(P03AlignmentTest, Icp3dRecoversYawRollAndOffset) {
  Eigen::Isometry3d T_true = YawOffset(10 * kDeg, Eigen::Vector3d(0.2, -0.1, 0.15));
  T_true.linear() = T_true.linear() * Eigen::AngleAxisd(3 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Case c = MakeCase(T_true);
  const AlignmentOutcome out = AlignToTemplate(*c.test, PointIndex(c.tmpl), Alignment::kIcp3d, IcpSettings{});
  const Eigen::Matrix3d R_err = out.T_template_test.topLeftCorner<3, 3>() * T_true.linear().transpose();
  EXPECT_LT(Eigen::AngleAxisd(R_err).angle(), 0.5 * kDeg);
  EXPECT_LT((out.T_template_test.block<3, 1>(0, 3) - T_true.translation()).norm(), 0.02);
  EXPECT_LT(out.objective / c.test->size(), 1e-3);  // mean squared residual of the sparse test (m^2)
}

TEST(P03AlignmentTest, MultipleYawStartsRecoverALargeYaw) {
  const Eigen::Isometry3d T_true = YawOffset(170 * kDeg, Eigen::Vector3d(0.1, 0.1, 0.0));
  const Case c = MakeCase(T_true);
  IcpSettings settings;
  settings.initial_yaws_rad = {0.0, M_PI / 2, M_PI, 3 * M_PI / 2};
  const AlignmentOutcome out = AlignToTemplate(*c.test, PointIndex(c.tmpl), Alignment::kIcp2d, settings);
  EXPECT_NEAR(std::remainder(YawOf(out.T_template_test) - 170 * kDeg, 2 * M_PI), 0.0, 0.5 * kDeg);
}

TEST(P03AlignmentTest, NoIcpIsTheCentroidShift) {
  // Pre-alignment alone (Sec. IV-A "no ICP") removes a pure offset exactly.
  const Cloud car = CarLike();
  const Cloud moved = Apply(car, YawOffset(0.0, Eigen::Vector3d(12.0, -3.0, 0.4)));
  const Cloud::Ptr a = Translated(car, PrealignOffset(car, 0.0, Alignment::kNone));
  const Cloud::Ptr b = Translated(moved, PrealignOffset(moved, 0.4, Alignment::kNone));
  const AlignmentOutcome out = AlignToTemplate(*b, PointIndex(a), Alignment::kNone, IcpSettings{});
  EXPECT_TRUE(out.T_template_test.isIdentity());
  EXPECT_EQ(out.iterations, 0);
  EXPECT_NEAR(SymmetricResidualEq2(*b, PointIndex(b), out.T_template_test, PointIndex(a), false), 0.0, 1e-5);
}

TEST(P03AlignmentTest, Icp2dPrealignmentPutsTheGroundAtZero) {
  const Cloud car = CarLike();  // lowest point at z = 0.3, ground at z = 0
  const Cloud moved = Apply(car, YawOffset(0.0, Eigen::Vector3d(5.0, 2.0, 1.7)));
  const Eigen::Vector3d offset = PrealignOffset(moved, /*ground_z_m=*/1.7, Alignment::kIcp2d);
  const Cloud::Ptr pre = Translated(moved, offset);
  double mx = 0, my = 0, min_z = 1e9;
  for (const auto& p : *pre) {
    mx += p.x;
    my += p.y;
    min_z = std::min<double>(min_z, p.z);
  }
  EXPECT_NEAR(mx / pre->size(), 0.0, 1e-4);
  EXPECT_NEAR(my / pre->size(), 0.0, 1e-4);
  EXPECT_NEAR(min_z, 0.3, 1e-5);  // the car's own height above the ground is kept
  EXPECT_NEAR(offset.z(), -1.7, 1e-12);
}

Cloud Points(std::initializer_list<Eigen::Vector3f> pts) {
  Cloud c;
  for (const auto& p : pts) c.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  c.width = c.size();
  c.height = 1;
  return c;
}

TEST(P03ResidualTest, Eq1AndEq2OnHandComputedPointSets) {
  // A = {(0,0,0), (1,0,0)}, B = {(0,0,0), (0,0,2), (0,3,0)}.
  // A->B nearest distances: 0, 1 (sum 1, mean 1/2). B->A: 0, 2, 3 (sum 5, mean 5/3).
  const Cloud::Ptr a = Share(Points({{0, 0, 0}, {1, 0, 0}}));
  const Cloud::Ptr b = Share(Points({{0, 0, 0}, {0, 0, 2}, {0, 3, 0}}));
  const PointIndex ia(a), ib(b);
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  EXPECT_DOUBLE_EQ(IcpResidualEq1(*a, I, ib, false), 1.0);
  EXPECT_DOUBLE_EQ(IcpResidualEq1(*b, I, ia, false), 5.0);
  EXPECT_DOUBLE_EQ(IcpResidualEq1(*b, I, ia, true), 0.0 + 4.0 + 9.0);
  EXPECT_DOUBLE_EQ(SymmetricResidualEq2(*a, ia, I, ib, false), 0.5 + 5.0 / 3.0);
  EXPECT_DOUBLE_EQ(SymmetricResidualEq2(*b, ib, I, ia, false), 0.5 + 5.0 / 3.0);  // symmetric
  EXPECT_DOUBLE_EQ(SymmetricResidualEq2(*a, ia, I, ib, true), 0.5 + 13.0 / 3.0);
}

TEST(P03ResidualTest, Eq2IsSymmetricUnderATransform) {
  // Test mapped by T onto the template == template mapped by T^-1 onto the test.
  const Cloud car = CarLike(0.2);
  const Cloud::Ptr a = Share(car);
  const Cloud::Ptr b = Share(Apply(*testing::Pole().makeShared(), YawOffset(0.3, Eigen::Vector3d(1.0, 0.5, 0.2))));
  Eigen::Isometry3d T = YawOffset(0.4, Eigen::Vector3d(-0.3, 0.2, 0.1));
  const double ab = SymmetricResidualEq2(*a, PointIndex(a), T.matrix(), PointIndex(b), false);
  const double ba = SymmetricResidualEq2(*b, PointIndex(b), T.inverse().matrix(), PointIndex(a), false);
  EXPECT_NEAR(ab, ba, 1e-5 * ab);
  // Eq. 1 is not symmetric (the paper's pole-vs-wall argument).
  EXPECT_GT(std::abs(IcpResidualEq1(*a, T.matrix(), PointIndex(b), false) / a->size() -
                     IcpResidualEq1(*b, T.inverse().matrix(), PointIndex(a), false) / b->size()),
            0.01);
}

TEST(P03GlobalPcaTest, FeatureOfAKnownCloud) {
  // (±2, 0), (0, ±1) with z = 1, -1, 1, -1: Cov_xy = diag(2, 0.5), Var(z) = 1. Rotating in x-y and
  // translating must not change it.
  Cloud c = Points({{2, 0, 1}, {-2, 0, -1}, {0, 1, 1}, {0, -1, -1}});
  auto f = GlobalPcaFeature(c);
  EXPECT_NEAR(f[0], 0.5, 1e-12);
  EXPECT_NEAR(f[1], 2.0, 1e-12);
  EXPECT_NEAR(f[2], 1.0, 1e-12);
  const Cloud moved = Apply(c, YawOffset(0.7, Eigen::Vector3d(10, -4, 3)));
  f = GlobalPcaFeature(moved);
  EXPECT_NEAR(f[0], 0.5, 1e-5);
  EXPECT_NEAR(f[1], 2.0, 1e-5);
  EXPECT_NEAR(f[2], 1.0, 1e-5);
}

}  // namespace
}  // namespace perceptbench::p03
