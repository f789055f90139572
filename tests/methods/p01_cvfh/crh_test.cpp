// CRH (paper Eq. 6) and roll recovery from the cross power spectrum (Sec. III-C).
#include "methods/p01_cvfh/crh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "methods/api/oriented_cloud.h"
#include "methods/p01_cvfh/cvfh.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench::p01 {
namespace {

using test_support::kPi;

double AngleDiffDeg(double a_rad, double b_rad) {
  double d = std::fmod(std::abs(a_rad - b_rad), 2 * kPi);
  if (d > kPi) d = 2 * kPi - d;
  return d * 180.0 / kPi;
}

TEST(P01CrhTest, RotationToOpticalAxisTakesTheCentroidDirectionToZ) {
  for (const Eigen::Vector3d c : {Eigen::Vector3d(0.1, -0.2, 0.8), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-0.5, 0.3, 0.4)}) {
    const Eigen::Matrix3d R = RotationToOpticalAxis(c);
    EXPECT_LT((R * c.normalized() - Eigen::Vector3d::UnitZ()).norm(), 1e-12) << c.transpose();
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  }
}

TEST(P01CrhTest, CrossPowerSpectrumIsTheCircularCorrelation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 3.0f);
  std::vector<float> s(kCrhBins), m(kCrhBins);
  for (int i = 0; i < kCrhBins; ++i) {
    s[i] = u(rng);
    m[i] = u(rng);
  }
  const std::vector<double> R = CrossPowerSpectrum(s, m);
  for (int k = 0; k < kCrhBins; ++k) {
    double direct = 0.0;
    for (int i = 0; i < kCrhBins; ++i) direct += double(s[i]) * m[((i - k) % kCrhBins + kCrhBins) % kCrhBins];
    EXPECT_NEAR(R[k], direct, 1e-3 * std::abs(direct)) << k;
  }
  // A histogram shifted by 7 bins correlates best at k = 7 (28 degrees).
  std::vector<float> shifted(kCrhBins);
  for (int i = 0; i < kCrhBins; ++i) shifted[(i + 7) % kCrhBins] = m[i];
  const std::vector<double> rolls = SelectRollPeaks(CrossPowerSpectrum(shifted, m), 0.9, 12.0, 0);
  ASSERT_FALSE(rolls.empty());
  EXPECT_NEAR(rolls.front() * 180.0 / kPi, 28.0, 1e-9);
}

TEST(P01CrhTest, PeakSelectionKeepsPeaksAboveTheThresholdOutsideTheBand) {
  std::vector<double> R(kCrhBins, 0.0);
  R[10] = 1.0;   // 40 deg: the maximum
  R[11] = 0.99;  // 44 deg: within 12 deg of the maximum -> dropped
  R[13] = 0.95;  // 52 deg: exactly 12 deg away -> kept
  R[50] = 0.92;  // 200 deg: kept
  R[89] = 0.91;  // 356 deg: kept (44 deg from 40 around the circle)
  R[60] = 0.89;  // below 0.9 max -> dropped
  const std::vector<double> rolls = SelectRollPeaks(R, 0.9, 12.0, 0);
  ASSERT_EQ(rolls.size(), 4u);
  EXPECT_NEAR(rolls[0] * 180 / kPi, 40.0, 1e-9);
  EXPECT_NEAR(rolls[1] * 180 / kPi, 52.0, 1e-9);
  EXPECT_NEAR(rolls[2] * 180 / kPi, 200.0, 1e-9);
  EXPECT_NEAR(rolls[3] * 180 / kPi, 356.0, 1e-9);
  EXPECT_EQ(SelectRollPeaks(R, 0.9, 12.0, 2).size(), 2u);
  EXPECT_TRUE(SelectRollPeaks({}, 0.9, 12.0, 0).empty());
}

/// The camera-frame cloud rotated by `roll` about the optical axis (z): the view a camera rolled by
/// -roll would see.
pcl::PointCloud<pcl::PointXYZRGB> Rolled(const pcl::PointCloud<pcl::PointXYZRGB>& cloud, double roll) {
  const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(roll), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  pcl::PointCloud<pcl::PointXYZRGB> out;
  for (const auto& p : cloud) {
    if (!std::isfinite(p.x)) continue;
    pcl::PointXYZRGB q = p;
    q.getVector3fMap() = R * p.getVector3fMap();
    out.push_back(q);
  }
  return out;
}

TEST(P01CrhTest, RecoversTheRollOfARolledViewWithin4Degrees) {
  const auto& data = testing::ConformanceViews();
  ASSERT_TRUE(data.ok()) << data.status().message();
  // The mug (no rotational symmetry): a level held-out view.
  const testing::ConformanceView* mug = nullptr;
  for (const auto& v : data.value().held_out) {
    if (v.model_id == "mug_00" && mug == nullptr) mug = &v;
  }
  ASSERT_NE(mug, nullptr);
  OrientedCloudOptions options;
  Sample base = mug->labeled.sample;
  Result<pcl::PointCloud<pcl::PointNormal>::Ptr> model = MakeOrientedCloud(base, "p01_test", options, nullptr);
  ASSERT_TRUE(model.ok()) << model.status().message();
  Result<std::vector<DescriptorRegion>> model_regions = ComputeCvfh(*model.value(), CvfhOptions{});
  ASSERT_TRUE(model_regions.ok());
  // The whole view's centroid as the CRH anchor (one stable axis, independent of region order).
  Eigen::Vector3f c_model = Eigen::Vector3f::Zero();
  for (const auto& p : *model.value()) c_model += p.getVector3fMap();
  c_model /= float(model.value()->size());
  const std::vector<float> crh_model = ComputeCrh(*model.value(), c_model);

  for (const bool refine : {false, true}) {
  double worst = 0.0;
  for (const double roll_deg : {17.0, 45.0, 90.0, 133.0, 200.0, 271.0, 330.0}) {
    const double roll = roll_deg * kPi / 180.0;
    Sample rolled = base;
    rolled.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(Rolled(*base.cloud, roll));
    // Re-voxelised and re-estimated from scratch: the axis-aligned voxel grid samples the rolled view
    // differently, as a real rolled camera would.
    Result<pcl::PointCloud<pcl::PointNormal>::Ptr> scene = MakeOrientedCloud(rolled, "p01_test", options, nullptr);
    ASSERT_TRUE(scene.ok()) << scene.status().message();
    Eigen::Vector3f c_scene = Eigen::Vector3f::Zero();
    for (const auto& p : *scene.value()) c_scene += p.getVector3fMap();
    c_scene /= float(scene.value()->size());
    const std::vector<double> rolls =
        SelectRollPeaks(CrossPowerSpectrum(ComputeCrh(*scene.value(), c_scene), crh_model), 0.9, 12.0, 5, refine);
    ASSERT_FALSE(rolls.empty());
    // The best peak's alignment, as a rotation, against the true roll about z.
    const Eigen::Isometry3d T = RollAlignment(c_scene.cast<double>(), c_model.cast<double>(), rolls.front());
    const Eigen::Matrix3d truth = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double rotation_error_deg =
        Eigen::AngleAxisd(T.linear() * truth.transpose()).angle() * 180.0 / kPi;
    const double roll_error_deg = AngleDiffDeg(rolls.front(), roll);
    std::cout << "[p01 crh] refine " << refine << ", roll " << roll_deg << " deg: best peak " << rolls.front() * 180 / kPi << " deg ("
              << rolls.size() << " peaks), roll error " << roll_error_deg << " deg, rotation error "
              << rotation_error_deg << " deg\n";
    // Plain 4-degree bins (the paper): within one bin plus sampling noise; refined: within 4 degrees.
    EXPECT_LE(roll_error_deg, refine ? 4.0 : 4.5) << "roll " << roll_deg;
    EXPECT_LE(rotation_error_deg, refine ? 4.0 : 4.5) << "roll " << roll_deg;
    EXPECT_LE(rolls.size(), 5u);
    worst = std::max(worst, roll_error_deg);
  }
  std::cout << "[p01 crh] refine " << refine << ": worst roll error " << worst << " deg\n";
  }
}

}  // namespace
}  // namespace perceptbench::p01
