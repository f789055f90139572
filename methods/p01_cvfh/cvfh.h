// Paper p01 (Aldoma, Vincze, Rusu, "0-Order Affordances through CAD-Model Recognition and 6DOF Pose
// Estimation", 2011), Sec. III-A/B: the Clustered Viewpoint Feature Histogram, implemented from the
// paper's equations (Eqs. 1-5). PCL is used for the kd-tree (and, optionally, normals); the
// histogram itself is ours because pcl::CVFHEstimation differs from the paper in several places
// (methods/p01_cvfh/README.md lists them; tests/methods/p01_cvfh/cvfh_test.cpp measures them).
//
// Frames: every point, normal and centroid is in the sensor frame (x right, y down, z forward,
// metres) with the sensor at the origin.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::p01 {

/// Bins of the paper's CVFH (Eq. 3): alpha, phi, theta, SDC 45 each, beta (viewpoint) 128.
inline constexpr int kAngleBins = 45;
inline constexpr int kViewpointBins = 128;
inline constexpr int kCvfhBins = 4 * kAngleBins + kViewpointBins;  // 308
/// Bins of the paper's VFH (Sec. III: "the VFH descriptor has 263 dimensions"): alpha, phi, theta,
/// beta, without the SDC.
inline constexpr int kVfh263Bins = 3 * kAngleBins + kViewpointBins;  // 263

/// One descriptor of a view and the stable region it was built on.
struct DescriptorRegion {
  std::vector<float> histogram;
  /// Centroid of the region (CVFH: stable region; VFH / ESF: whole view), sensor frame, metres. The
  /// CRH and the alignment of two views are anchored here (Sec. III-C).
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  /// Mean normal of the region, unit length (zero when the descriptor has none, e.g. ESF).
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  /// Points of the view in the region (the whole view for global descriptors).
  int num_points = 0;
};

/// Settings of the stable-region clustering (Sec. III-B) and the histogram (Sec. III-A).
struct CvfhOptions {
  /// Points whose curvature (pcl::NormalEstimation surface variation lambda0 / sum lambda, in
  /// [0, 1/3]) exceeds this are left out of the region growing ("removing points with high
  /// curvature"). The paper gives no value; 0.03 is pcl::CVFHEstimation's default.
  double curvature_threshold = 0.03;
  /// t_d of Eq. 5, metres: 3 x the 5 mm voxel (paper Sec. III-B).
  double region_distance_m = 0.015;
  /// t_n of Eq. 5 is cos(region_angle_deg); 10 degrees (paper Sec. III-B).
  double region_angle_deg = 10.0;
  /// Regions with fewer points are not stable regions. The paper gives no value; 50 is
  /// pcl::CVFHEstimation's default.
  int min_region_points = 50;
  /// Divide each sub-histogram by the number of points (PCL's normalize_bins: each block sums to
  /// 100). The paper counts absolute numbers ("to avoid scale invariance"): false.
  bool normalize_bins = false;
  /// pcl::CVFHEstimation re-estimates the normals of the curvature-filtered points (radius
  /// recompute_normal_radius_m) and grows regions / averages normals with those; the paper uses
  /// the view's normals. False = paper. True only to compare with PCL.
  bool recompute_normals = false;
  /// Radius of that re-estimation, metres (pcl::CVFHEstimation's radius_normals, default 3 x 5 mm);
  /// also used by OUR-CVFH, which always re-estimates.
  double recompute_normal_radius_m = 0.015;

  /// Names the bad field (datasets/core/param_checks.h form).
  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("curvature_threshold", curvature_threshold);
    f("region_distance_m", region_distance_m);
    f("region_angle_deg", region_angle_deg);
    f("min_region_points", min_region_points);
    f("normalize_bins", normalize_bins);
    f("recompute_normals", recompute_normals);
    f("recompute_normal_radius_m", recompute_normal_radius_m);
  }
};

/// The CVFH set H of one view (Sec. III-A): one DescriptorRegion per stable region, histogram
/// (alpha, phi, theta, SDC, beta) of kCvfhBins values computed over ALL points of the view with the
/// region's centroid and mean normal as Darboux origin (Eqs. 1-4). When no stable region is found,
/// a single descriptor over the whole view (its centroid and mean normal) is returned, as PCL does
/// (the paper does not say). `cloud` must be dense with unit normals (MakeOrientedCloud's output).
/// Regions are ordered by their smallest point index (deterministic). Errors: fewer than 2 points.
Result<std::vector<DescriptorRegion>> ComputeCvfh(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                  const CvfhOptions& options);

/// The stable regions alone (Sec. III-B, Eq. 5): indices into `cloud` per region, each sorted,
/// regions ordered by their first index. Points above the curvature threshold belong to none.
std::vector<std::vector<int>> StableRegions(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                            const CvfhOptions& options);

/// The paper's histogram for a given Darboux origin (centroid pc, unit normal nc), over all points
/// of `cloud` (Eqs. 1-4). With include_sdc = false the 45 SDC bins are left out (the paper's 263-bin
/// VFH layout alpha, phi, theta, beta). Bins: cos(alpha), cos(phi) and cos(beta) uniformly over
/// [-1, 1], theta over [-pi, pi], SDC = |pc - pi|^2 / max_i |pc - pi|^2 over [0, 1].
std::vector<float> DarbouxHistogram(const pcl::PointCloud<pcl::PointNormal>& cloud, const Eigen::Vector3f& pc,
                                    const Eigen::Vector3f& nc, bool include_sdc, bool normalize_bins);

}  // namespace perceptbench::p01
