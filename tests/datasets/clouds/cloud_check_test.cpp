#include "datasets/clouds/cloud_check.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>

namespace perceptbench {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

pcl::PointCloud<pcl::PointXYZ> Organized3x2WithHoles() {
  pcl::PointCloud<pcl::PointXYZ> c(3, 2);
  for (size_t i = 0; i < c.size(); ++i) c[i] = pcl::PointXYZ(0.1f * i, 0.0f, 1.0f);
  c[1].z = kNaN;
  c[4].x = kInf;
  c.is_dense = false;
  return c;
}

TEST(CloudCheckTest, EmptyCloudIsEmptyInput) {
  pcl::PointCloud<pcl::PointXYZ> c;
  const Status s = CheckCloudForAlgorithm(c, "vfh");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(s.message().rfind("vfh: empty_input", 0), 0u) << s.message();
}

TEST(CloudCheckTest, NonFiniteRejectedUnlessAllowedAndLyingIsDenseAlwaysRejected) {
  auto c = Organized3x2WithHoles();
  Status s = CheckCloudForAlgorithm(c, "icp");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("2 of 6 points are not finite (first at index 1)"), std::string::npos)
      << s.message();
  CloudRequirements allow;
  allow.allow_non_finite = true;
  EXPECT_TRUE(CheckCloudForAlgorithm(c, "organized_normals", allow).ok());
  c.is_dense = true;  // the flag lies
  s = CheckCloudForAlgorithm(c, "organized_normals", allow);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("is_dense is true"), std::string::npos) << s.message();
  EXPECT_FALSE(RecomputeIsDense(c));
  EXPECT_FALSE(c.is_dense);
  EXPECT_EQ(CountFinitePoints(c), 4u);
}

TEST(CloudCheckTest, OrganizationAndMinimumPoints) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 3; ++i) c.push_back(pcl::PointXYZ(i, 0, 1));
  EXPECT_TRUE(CheckCloudForAlgorithm(c, "x").ok());
  CloudRequirements req;
  req.require_organized = true;
  EXPECT_NE(CheckCloudForAlgorithm(c, "x", req).message().find("organized"), std::string::npos);
  req = {};
  req.min_points = 4;
  EXPECT_NE(CheckCloudForAlgorithm(c, "x", req).message().find("empty_input"), std::string::npos);
  c.width = 7;  // inconsistent with size
  EXPECT_NE(CheckCloudForAlgorithm(c, "x").message().find("!= size"), std::string::npos);
}

TEST(CloudCheckTest, NanNormalsCountAsNonFinite) {
  pcl::PointCloud<pcl::PointNormal> c;
  pcl::PointNormal p;
  p.x = p.y = 0;
  p.z = 1;
  p.normal_x = p.normal_y = 0;
  p.normal_z = 1;
  c.push_back(p);
  p.normal_x = kNaN;
  c.push_back(p);
  c.is_dense = true;
  EXPECT_EQ(CountFinitePoints(c), 1u);
  EXPECT_FALSE(CheckCloudForAlgorithm(c, "vfh").ok());
  pcl::PointCloud<pcl::Normal> normals;
  normals.push_back(pcl::Normal(0, 0, 1));
  normals.push_back(pcl::Normal(kNaN, 0, 1));
  EXPECT_EQ(CountFinitePoints(normals), 1u);
}

TEST(CloudCheckTest, SanitizeDropsNonFiniteAndReportsSourceIndices) {
  const auto in = Organized3x2WithHoles();
  pcl::PointCloud<pcl::PointXYZ> out;
  const auto r = SanitizeCloud(in, &out);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(out.size(), 4u);
  EXPECT_EQ(out.height, 1u);
  EXPECT_EQ(out.width, 4u);
  EXPECT_TRUE(out.is_dense);
  EXPECT_EQ(r->source_indices, (std::vector<int>{0, 2, 3, 5}));
  EXPECT_FALSE(r->organized);
  EXPECT_TRUE(CheckCloudForAlgorithm(out, "icp").ok());
}

TEST(CloudCheckTest, SanitizeKeepsOrganisationWithNaNInPlace) {
  auto c = Organized3x2WithHoles();
  c.is_dense = true;  // lie; must be recomputed
  SanitizeOptions keep;
  keep.keep_organized = true;
  const auto r = SanitizeCloud(c, &c, keep);  // in place
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(c.width, 3u);
  EXPECT_EQ(c.height, 2u);
  EXPECT_FALSE(c.is_dense);
  EXPECT_TRUE(r->organized);
  EXPECT_TRUE(std::isnan(c[4].x) && std::isnan(c[4].y) && std::isnan(c[4].z));  // Inf became NaN
  EXPECT_FLOAT_EQ(c[5].x, 0.5f);
  CloudRequirements allow;
  allow.allow_non_finite = true;
  allow.require_organized = true;
  EXPECT_TRUE(CheckCloudForAlgorithm(c, "organized", allow).ok());
}

TEST(CloudCheckTest, SanitizeAllNaNIsEmptyInputAndLeavesOutputUntouched) {
  pcl::PointCloud<pcl::PointXYZRGB> in;
  pcl::PointXYZRGB p;
  p.x = p.y = p.z = kNaN;
  in.push_back(p);
  in.push_back(p);
  pcl::PointCloud<pcl::PointXYZRGB> out;
  out.push_back(pcl::PointXYZRGB());
  const auto r = SanitizeCloud(in, &out, {}, "cvfh");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("cvfh: empty_input: 0 finite of 2"), std::string::npos)
      << r.status().message();
  EXPECT_EQ(out.size(), 1u);
}

}  // namespace
}  // namespace perceptbench
