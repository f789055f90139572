// The other descriptors p01's pipeline is run with (paper Table I's VFH baseline; the issue's
// OUR-CVFH and ESF head-to-head rows), each wrapping its PCL estimator and returning the same
// DescriptorRegion set as ComputeCvfh so the matching / CRH / ICP stages are shared.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "methods/p01_cvfh/cvfh.h"

namespace perceptbench::p01 {

/// The paper's VFH baseline (Sec. III: "[VFH] has 263 dimensions"; Rusu et al. IROS 2010): PCL's
/// VFHEstimation (viewpoint at the sensor origin, fill_size_component off) with its 45 unused
/// shape-distribution bins dropped: f1 (theta), f2 (alpha), f3 (phi) 45 each + viewpoint 128 = 263.
/// normalize_bins as PCL (default true there: each block sums to 100). One region: the whole view
/// (centroid and mean normal of all points).
Result<std::vector<DescriptorRegion>> ComputeVfh263(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                    bool normalize_bins);

/// pcl::OURCVFHEstimation (Aldoma et al., DAGM 2012) with the stable-region settings of `options`
/// (curvature, t_d, t_n, min points, normalize_bins; normals re-estimated at
/// recompute_normal_radius_m as PCL always does). One DescriptorRegion per output signature (a
/// region can give several, one per SGURF axis ambiguity), anchored at its region's centroid. The
/// SGURF reference frames are not used: the pose comes from the shared CRH + ICP stages.
/// refine_clusters is PCL's setRefineClusters factor (a region keeps the points within
/// refine_clusters x t_n of its mean normal); <= 0 keeps every point of the region (refinement
/// off). PCL's default 1 aborts the process on some full-size views (README "OUR-CVFH").
Result<std::vector<DescriptorRegion>> ComputeOurCvfh(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                     const CvfhOptions& options, double refine_clusters = 0.0);

/// pcl::ESFEstimation (Wohlkinger & Vincze, ROBIO 2011; 640 bins) of the view's points. PCL 1.13
/// seeds rand() from time(nullptr) on every call (non-deterministic, and not thread-safe); our
/// instantiation draws from a per-thread generator reset to `seed` at each call instead, so the
/// descriptor is a function of (points, seed). One region: the whole view (centroid; normal = mean
/// normal).
Result<std::vector<DescriptorRegion>> ComputeEsf(const pcl::PointCloud<pcl::PointNormal>& cloud, uint32_t seed);

}  // namespace perceptbench::p01
