// Our CVFH (paper Eqs. 1-5) on synthetic shapes, and against pcl::CVFHEstimation on PCL's milk.pcd
// with matching settings (regions, centroids and the viewpoint block agree; the angle and SDC blocks
// differ by design, see methods/p01_cvfh/README.md — the test prints by how much).
#include "methods/p01_cvfh/cvfh.h"

#include <gtest/gtest.h>
#include <pcl/features/cvfh.h>
#include <pcl/io/pcd_io.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <iostream>
#include <numeric>

#include "datasets/core/data_root.h"
#include "methods/api/oriented_cloud.h"

namespace perceptbench::p01 {
namespace {

double BlockSum(const std::vector<float>& h, int begin, int size) {
  return std::accumulate(h.begin() + begin, h.begin() + begin + size, 0.0);
}

Sample ToSample(const pcl::PointCloud<pcl::PointXYZ>& xyz, const std::string& id) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  for (const auto& p : xyz) {
    pcl::PointXYZRGB q;
    q.getVector3fMap() = p.getVector3fMap();
    cloud->push_back(q);
  }
  Sample s;
  s.id = id;
  s.cloud = cloud;
  return s;
}

/// Two perpendicular 10 cm faces of a box left of the camera (camera at the origin): the front face
/// in the plane z = 0.6 (x in [-0.35, -0.25]) and the right side face in the plane x = -0.25 (z in
/// [0.6, 0.7]), both visible, 2.5 mm grid.
pcl::PointCloud<pcl::PointXYZ> BoxCorner() {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (float a = 0.0f; a <= 0.1f; a += 0.0025f) {
    for (float b = -0.05f; b <= 0.05f; b += 0.0025f) {
      cloud.push_back(pcl::PointXYZ(-0.35f + a, b, 0.6f));  // front face, normal -z
      cloud.push_back(pcl::PointXYZ(-0.25f, b, 0.6f + a));  // side face, normal +x
    }
  }
  return cloud;
}

pcl::PointCloud<pcl::PointNormal>::Ptr Oriented(const pcl::PointCloud<pcl::PointXYZ>& xyz) {
  OrientedCloudOptions options;  // 5 mm voxels, 15 mm normal radius
  Result<pcl::PointCloud<pcl::PointNormal>::Ptr> r = MakeOrientedCloud(ToSample(xyz, "test"), "p01_test", options, nullptr);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? r.value() : nullptr;
}

TEST(P01CvfhTest, TwoFacesGiveTwoStableRegionsWith308AbsoluteCountBins) {
  auto cloud = Oriented(BoxCorner());
  ASSERT_NE(cloud, nullptr);
  Result<std::vector<DescriptorRegion>> regions = ComputeCvfh(*cloud, CvfhOptions{});
  ASSERT_TRUE(regions.ok()) << regions.status().message();
  ASSERT_EQ(regions.value().size(), 2u) << "the edge's high-curvature points separate the two faces";
  const double n = cloud->size();
  for (const DescriptorRegion& r : regions.value()) {
    ASSERT_EQ(r.histogram.size(), static_cast<size_t>(kCvfhBins));
    // Absolute counts over the WHOLE view: SDC and beta blocks hold every point once; the angle
    // blocks every point except those on the normal line through the centroid.
    EXPECT_DOUBLE_EQ(BlockSum(r.histogram, 3 * kAngleBins, kAngleBins), n);
    EXPECT_DOUBLE_EQ(BlockSum(r.histogram, 4 * kAngleBins, kViewpointBins), n);
    for (int b = 0; b < 3; ++b) {
      EXPECT_LE(BlockSum(r.histogram, b * kAngleBins, kAngleBins), n);
      EXPECT_GE(BlockSum(r.histogram, b * kAngleBins, kAngleBins), n - 2);
    }
    EXPECT_GE(r.num_points, 50);
    EXPECT_NEAR(r.normal.norm(), 1.0f, 1e-5f);
  }
  // One region is the front face (normal ~ -z, centroid at z ~ 0.6), the other the side face.
  const auto& a = regions.value()[0];
  const auto& b = regions.value()[1];
  EXPECT_LT(std::abs(a.normal.dot(b.normal)), 0.2f) << "regions should be the two perpendicular faces";
}

TEST(P01CvfhTest, CountsAreNotNormalisedUnlessAsked) {
  auto cloud = Oriented(BoxCorner());
  ASSERT_NE(cloud, nullptr);
  CvfhOptions normalised;
  normalised.normalize_bins = true;
  Result<std::vector<DescriptorRegion>> raw = ComputeCvfh(*cloud, CvfhOptions{});
  Result<std::vector<DescriptorRegion>> norm = ComputeCvfh(*cloud, normalised);
  ASSERT_TRUE(raw.ok() && norm.ok());
  EXPECT_NEAR(BlockSum(norm.value()[0].histogram, 4 * kAngleBins, kViewpointBins), 100.0, 1e-3);
  EXPECT_GT(BlockSum(raw.value()[0].histogram, 4 * kAngleBins, kViewpointBins), 100.0);
}

TEST(P01CvfhTest, WithoutStableRegionsFallsBackToOneWholeViewDescriptor) {
  auto cloud = Oriented(BoxCorner());
  ASSERT_NE(cloud, nullptr);
  CvfhOptions options;
  options.min_region_points = 100000;
  Result<std::vector<DescriptorRegion>> regions = ComputeCvfh(*cloud, options);
  ASSERT_TRUE(regions.ok());
  ASSERT_EQ(regions.value().size(), 1u);
  EXPECT_EQ(regions.value()[0].num_points, static_cast<int>(cloud->size()));
  pcl::PointCloud<pcl::PointNormal> one;
  one.push_back(cloud->front());
  EXPECT_FALSE(ComputeCvfh(one, CvfhOptions{}).ok());
}

TEST(P01CvfhTest, RegionsDoNotDependOnPointOrder) {
  auto cloud = Oriented(BoxCorner());
  ASSERT_NE(cloud, nullptr);
  pcl::PointCloud<pcl::PointNormal> reversed(*cloud);
  std::reverse(reversed.points.begin(), reversed.points.end());
  const auto a = StableRegions(*cloud, CvfhOptions{});
  const auto b = StableRegions(reversed, CvfhOptions{});
  ASSERT_EQ(a.size(), b.size());
  std::vector<size_t> sa, sb;
  for (const auto& r : a) sa.push_back(r.size());
  for (const auto& r : b) sb.push_back(r.size());
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  EXPECT_EQ(sa, sb) << "Eq. 5 regions are connected components: the seed order must not matter";
}

TEST(P01CvfhTest, AgreesWithPclCvfhEstimationOnMilkWhereBothFollowThePaper) {
  Result<std::string> path = FindDataPath("pcl/milk.pcd");
  if (!path.ok()) GTEST_SKIP() << "PCL milk.pcd absent: " << path.status().message();
  pcl::PointCloud<pcl::PointXYZ> milk;
  ASSERT_EQ(pcl::io::loadPCDFile(path.value(), milk), 0) << path.value();
  auto cloud = Oriented(milk);
  ASSERT_NE(cloud, nullptr);

  // Matching settings: PCL re-estimates normals on the curvature-filtered points; ours does so too here.
  CvfhOptions ours;
  ours.recompute_normals = true;
  Result<std::vector<DescriptorRegion>> mine = ComputeCvfh(*cloud, ours);
  ASSERT_TRUE(mine.ok()) << mine.status().message();

  pcl::CVFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::VFHSignature308> pcl_cvfh;
  pcl_cvfh.setInputCloud(cloud);
  pcl_cvfh.setInputNormals(cloud);
  pcl_cvfh.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  pcl_cvfh.setViewPoint(0.0f, 0.0f, 0.0f);
  pcl_cvfh.setClusterTolerance(static_cast<float>(ours.region_distance_m));
  pcl_cvfh.setEPSAngleThreshold(static_cast<float>(ours.region_angle_deg * M_PI / 180.0));
  pcl_cvfh.setCurvatureThreshold(static_cast<float>(ours.curvature_threshold));
  pcl_cvfh.setMinPoints(ours.min_region_points);
  pcl_cvfh.setNormalizeBins(false);
  pcl_cvfh.setRadiusNormals(static_cast<float>(ours.recompute_normal_radius_m));
  pcl::PointCloud<pcl::VFHSignature308> signatures;
  pcl_cvfh.compute(signatures);
  std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>> centroids, normals;
  pcl_cvfh.getCentroidClusters(centroids);
  pcl_cvfh.getCentroidNormalClusters(normals);

  ASSERT_EQ(signatures.size(), mine.value().size()) << "number of stable regions";
  ASSERT_EQ(centroids.size(), mine.value().size());
  const double n = cloud->size();
  std::cout << "[p01 cvfh vs pcl] milk: " << cloud->size() << " points at 5 mm, " << signatures.size()
            << " stable regions\n";
  for (size_t i = 0; i < signatures.size(); ++i) {
    const DescriptorRegion& r = mine.value()[i];
    const float* p = signatures[i].histogram;
    // Nearly the same region: PCL's acos(dot) < eps rejects neighbours whose (re-estimated) normals
    // are identical up to rounding (dot > 1 -> NaN), so its regions lose a few points and the
    // centroid moves by a fraction of a millimetre. Mean normals differ a little more: PCL averages
    // the re-estimated normals, we the view's.
    EXPECT_LT((r.centroid - centroids[i]).norm(), 5e-4f) << "region " << i;
    const double normal_deg = std::acos(std::min(1.0f, r.normal.dot(normals[i].normalized()))) * 180.0 / M_PI;
    EXPECT_LT(normal_deg, 5.0) << "region " << i;
    // Viewpoint block: PCL bins n . (viewpoint - pc) / |..|, the paper n . pc / |pc| -> mirrored bins.
    double vp_l1 = 0.0;
    for (int k = 0; k < kViewpointBins; ++k) vp_l1 += std::abs(r.histogram[4 * kAngleBins + k] - p[180 + 127 - k]);
    EXPECT_LE(vp_l1, 0.01 * n) << "region " << i << ": viewpoint block";
    // Angle blocks: PCL's order is theta, alpha, phi; it bins the cosines alpha, phi on (c + pi) / 2 pi
    // (only the middle third of the bins is used) and swaps the pair's source and target per point.
    // SDC: PCL bins |d| / max|d|, the paper |d|^2 / max|d|^2. Report the L1 differences (fraction of
    // the 2 n mass of two blocks).
    auto l1 = [&](int ours_begin, int pcl_begin) {
      double d = 0.0;
      for (int k = 0; k < kAngleBins; ++k) d += std::abs(r.histogram[ours_begin + k] - p[pcl_begin + k]);
      return d / (2.0 * n);
    };
    std::cout << "[p01 cvfh vs pcl] region " << i << ": " << r.num_points << " points, centroid diff "
              << (r.centroid - centroids[i]).norm() * 1000 << " mm, mean normal diff " << normal_deg
              << " deg; L1/(2n): alpha " << l1(0, 45) << ", phi " << l1(45, 90) << ", theta " << l1(90, 0)
              << ", SDC " << l1(135, 135) << ", viewpoint " << vp_l1 / (2.0 * n) << "\n";
    // Totals: both count absolute numbers (setNormalizeBins(false)).
    EXPECT_NEAR(std::accumulate(p + 180, p + 308, 0.0), n, 1e-3);
    EXPECT_NEAR(BlockSum(r.histogram, 4 * kAngleBins, kViewpointBins), n, 1e-3);
  }
}

}  // namespace
}  // namespace perceptbench::p01
