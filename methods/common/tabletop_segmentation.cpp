#include "methods/common/tabletop_segmentation.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace perceptbench {
namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

Status TabletopSegmentationParams::Validate() const {
  auto bad = [](const std::string& f, const std::string& why) {
    return InvalidInput("TabletopSegmentationParams." + f + ": " + why);
  };
  if (!(plane_distance_m > 0 && plane_distance_m < 1)) return bad("plane_distance_m", "must be in (0, 1)");
  if (plane_max_iterations < 1 || plane_max_iterations > 100000) return bad("plane_max_iterations", "must be in [1, 100000]");
  if (plane_fit_stride < 1 || plane_fit_stride > 1000) return bad("plane_fit_stride", "must be in [1, 1000]");
  if (height_arithmetic != PlaneHeightArithmetic::kDouble && height_arithmetic != PlaneHeightArithmetic::kFloat) {
    return bad("height_arithmetic", "must be kDouble or kFloat");
  }
  if (!(min_height_m >= 0 && min_height_m < max_height_m)) return bad("min_height_m", "need 0 <= min_height_m < max_height_m");
  if (!(cluster_tolerance_m > 0 && cluster_tolerance_m < 1)) return bad("cluster_tolerance_m", "must be in (0, 1)");
  if (min_cluster_points < 1 || min_cluster_points > max_cluster_points) {
    return bad("min_cluster_points", "need 1 <= min_cluster_points <= max_cluster_points");
  }
  return Status::Ok();
}

void OrderClusters(std::vector<std::vector<int>>* clusters) {
  for (auto& c : *clusters) std::sort(c.begin(), c.end());
  std::stable_sort(clusters->begin(), clusters->end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
}

TabletopSegmentation WithPlaneStage(const DominantPlane& plane) {
  TabletopSegmentation out;
  out.normal = plane.normal;
  out.d = plane.d;
  out.plane_inliers = plane.plane_inliers;
  out.plane_ms = plane.plane_ms;
  return out;
}

Result<DominantPlane> FindDominantPlane(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                                        const TabletopSegmentationParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  DominantPlane out;
  const auto t0 = Clock::now();
  // Finite points only (PCL's SAC and k-d tree misbehave on NaN), with their input indices.
  std::vector<int> finite;
  finite.reserve(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite.push_back(static_cast<int>(i));
  }
  if (finite.size() < 100) return InvalidInput("SegmentTabletop: fewer than 100 finite points");
  pcl::PointCloud<pcl::PointXYZ>::Ptr fit(new pcl::PointCloud<pcl::PointXYZ>);
  for (size_t k = 0; k < finite.size(); k += params.plane_fit_stride) {
    const auto& p = cloud[finite[k]];
    fit->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  }
  fit->is_dense = true;
  pcl::SACSegmentation<pcl::PointXYZ> sac;  // deterministic: PCL seeds its RNG with a constant (random_ = false)
  sac.setOptimizeCoefficients(params.optimize_plane);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(params.plane_distance_m);
  sac.setMaxIterations(params.plane_max_iterations);
  sac.setInputCloud(fit);
  pcl::ModelCoefficients coefficients;
  pcl::PointIndices inliers;
  sac.segment(inliers, coefficients);
  if (inliers.indices.empty() || coefficients.values.size() != 4) {
    return InvalidInput("SegmentTabletop: no dominant plane found");
  }
  // Both forms oriented towards the camera at the origin (n . 0 + d > 0).
  Eigen::Vector4f plane_f(coefficients.values[0], coefficients.values[1], coefficients.values[2],
                          coefficients.values[3]);
  if (plane_f[3] < 0) plane_f = -plane_f;
  Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  double d = coefficients.values[3];
  const double norm = n.norm();
  if (!(norm > 0)) return InvalidInput("SegmentTabletop: degenerate plane");
  n /= norm;
  d /= norm;
  if (d < 0) {
    n = -n;
    d = -d;
  }
  out.normal = n;
  out.d = d;
  const bool in_float = params.height_arithmetic == PlaneHeightArithmetic::kFloat;
  // Object candidates: above the plane (towards the camera side) within (min, max] height.
  for (int i : finite) {
    const auto& p = cloud[i];
    const double h = in_float ? static_cast<double>(plane_f.head<3>().dot(p.getVector3fMap()) + plane_f[3])
                              : n.dot(Eigen::Vector3d(p.x, p.y, p.z)) + d;
    if (std::abs(h) <= params.plane_distance_m) ++out.plane_inliers;
    if (h > params.min_height_m && h <= params.max_height_m) out.above.push_back(i);
  }
  out.plane_ms = ElapsedMs(t0);
  return out;
}

Result<TabletopSegmentation> SegmentTabletop(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                                             const TabletopSegmentationParams& params) {
  PB_ASSIGN_OR_RETURN(const DominantPlane plane, FindDominantPlane(cloud, params));
  TabletopSegmentation out = WithPlaneStage(plane);
  const auto t0 = Clock::now();
  pcl::PointCloud<pcl::PointXYZ>::Ptr above(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i : plane.above) {
    const auto& p = cloud[i];
    above->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  }
  above->is_dense = true;
  const std::vector<int>& above_index = plane.above;
  if (!above->empty()) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(above);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(params.cluster_tolerance_m);
    ec.setMinClusterSize(params.min_cluster_points);
    ec.setMaxClusterSize(params.max_cluster_points);
    ec.setSearchMethod(tree);
    ec.setInputCloud(above);
    std::vector<pcl::PointIndices> clusters;
    ec.extract(clusters);  // PCL returns them largest first
    for (const auto& c : clusters) {
      std::vector<int> idx;
      idx.reserve(c.indices.size());
      for (int k : c.indices) idx.push_back(above_index[k]);
      out.clusters.push_back(std::move(idx));
    }
    OrderClusters(&out.clusters);
  }
  out.cluster_ms = ElapsedMs(t0);
  return out;
}

}  // namespace perceptbench
