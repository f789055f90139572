#include "methods/common/organized_segmentation.h"

#include <pcl/common/angles.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/segmentation/edge_aware_plane_comparator.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/planar_region.h>

#include <cmath>
#include <string>

namespace perceptbench {
namespace {
using Clock = std::chrono::steady_clock;
using Point = pcl::PointXYZRGB;
}  // namespace

Status OrganizedSegmentationParams::Validate() const {
  auto bad = [](const std::string& f, const std::string& why) {
    return InvalidInput("OrganizedSegmentationParams." + f + ": " + why);
  };
  if (!(normal_max_depth_change > 0 && normal_max_depth_change < 1)) return bad("normal_max_depth_change", "must be in (0, 1)");
  if (!(normal_smoothing_px >= 1 && normal_smoothing_px <= 200)) return bad("normal_smoothing_px", "must be in [1, 200]");
  if (plane_min_inliers < 3) return bad("plane_min_inliers", "must be >= 3");
  if (!(plane_angular_deg > 0 && plane_angular_deg < 90)) return bad("plane_angular_deg", "must be in (0, 90)");
  if (!(plane_distance_m > 0 && plane_distance_m < 1)) return bad("plane_distance_m", "must be in (0, 1)");
  if (!(plane_max_curvature > 0 && plane_max_curvature <= 1)) return bad("plane_max_curvature", "must be in (0, 1]");
  if (!(cluster_distance_m > 0 && cluster_distance_m < 1)) return bad("cluster_distance_m", "must be in (0, 1)");
  if (min_cluster_points < 1) return bad("min_cluster_points", "must be >= 1");
  return Status::Ok();
}

Result<TabletopSegmentation> SegmentOrganized(const pcl::PointCloud<Point>& cloud, const TabletopSegmentationParams& table,
                                              const OrganizedSegmentationParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_RETURN_IF_ERROR(table.Validate());
  if (!cloud.isOrganized() || cloud.height < 3 || cloud.width < 3) {
    return InvalidInput("SegmentOrganized: needs an organized cloud (got " + std::to_string(cloud.width) + " x " +
                        std::to_string(cloud.height) + ")");
  }
  int finite = 0;
  for (const auto& p : cloud) finite += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  if (finite < 100) return InvalidInput("SegmentOrganized: fewer than 100 finite points");
  TabletopSegmentation out;
  auto t0 = Clock::now();
  const pcl::PointCloud<Point>::ConstPtr input = cloud.makeShared();
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::IntegralImageNormalEstimation<Point, pcl::Normal> ne;
  ne.setNormalEstimationMethod(ne.COVARIANCE_MATRIX);
  ne.setMaxDepthChangeFactor(static_cast<float>(params.normal_max_depth_change));
  ne.setNormalSmoothingSize(static_cast<float>(params.normal_smoothing_px));
  ne.setInputCloud(input);
  ne.compute(*normals);  // NaN normals where the window has no valid depth

  pcl::OrganizedMultiPlaneSegmentation<Point, pcl::Normal, pcl::Label> mps;
  mps.setMinInliers(static_cast<unsigned>(params.plane_min_inliers));
  mps.setAngularThreshold(pcl::deg2rad(params.plane_angular_deg));
  mps.setDistanceThreshold(params.plane_distance_m);
  mps.setMaximumCurvature(params.plane_max_curvature);
  if (params.edge_aware) {
    // The distance map (pixels to the nearest depth edge) lives in `ne`, which outlives the segmentation.
    auto edge_aware = std::make_shared<pcl::EdgeAwarePlaneComparator<Point, pcl::Normal>>();
    edge_aware->setDistanceMap(ne.getDistanceMap());
    mps.setComparator(edge_aware);
  }
  mps.setInputNormals(normals);
  mps.setInputCloud(input);
  std::vector<pcl::PlanarRegion<Point>, Eigen::aligned_allocator<pcl::PlanarRegion<Point>>> regions;
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> inliers, label_indices, boundaries;
  pcl::PointCloud<pcl::Label>::Ptr plane_labels(new pcl::PointCloud<pcl::Label>);
  if (params.refine) {
    mps.segmentAndRefine(regions, coefficients, inliers, plane_labels, label_indices, boundaries);
  } else {
    mps.segment(coefficients, inliers);
  }
  // The dominant plane: the planar region with the most inliers.
  size_t best = inliers.size();
  for (size_t r = 0; r < inliers.size(); ++r) {
    if (coefficients[r].values.size() != 4) continue;
    if (best == inliers.size() || inliers[r].indices.size() > inliers[best].indices.size()) best = r;
  }
  if (best == inliers.size()) return InvalidInput("SegmentOrganized: no planar region found");
  Eigen::Vector3d n(coefficients[best].values[0], coefficients[best].values[1], coefficients[best].values[2]);
  double d = coefficients[best].values[3];
  if (!(n.norm() > 0)) return InvalidInput("SegmentOrganized: degenerate plane");
  d /= n.norm();
  n.normalize();
  if (d < 0) {  // oriented towards the camera at the origin, as SegmentTabletop's
    n = -n;
    d = -d;
  }
  out.normal = n;
  out.d = d;
  out.plane_inliers = static_cast<int>(inliers[best].indices.size());
  // Object candidates: label 0; the dominant plane, the points outside the height band and the
  // invalid pixels: label 1.
  std::vector<bool> on_plane(cloud.size(), false);
  for (int i : inliers[best].indices) on_plane[i] = true;
  pcl::PointCloud<pcl::Label>::Ptr candidates(new pcl::PointCloud<pcl::Label>);
  candidates->width = cloud.width;
  candidates->height = cloud.height;
  candidates->resize(cloud.size());
  std::vector<bool> is_candidate(cloud.size(), false);
  for (size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    const double h = n.dot(Eigen::Vector3d(p.x, p.y, p.z)) + d;  // NaN for an invalid pixel
    is_candidate[i] = !on_plane[i] && h > table.min_height_m && h <= table.max_height_m;
    (*candidates)[i].label = is_candidate[i] ? 0u : 1u;
  }
  out.plane_ms = ElapsedMs(t0);

  t0 = Clock::now();
  auto comparator = std::make_shared<pcl::EuclideanClusterComparator<Point, pcl::Label>>();
  comparator->setInputCloud(input);
  comparator->setLabels(candidates);
  // PCL 1.13's comparator joins two pixels only when both labels ARE in its "exclude" set (its header:
  // "If a label is not specified, it's assumed by default that it's intended be excluded"), so the set
  // holds the candidates' label; the synthetic test fails if that reading is wrong.
  auto clustered = std::make_shared<pcl::EuclideanClusterComparator<Point, pcl::Label>::ExcludeLabelSet>();
  clustered->insert(0u);
  comparator->setExcludeLabels(clustered);
  comparator->setDistanceThreshold(static_cast<float>(params.cluster_distance_m), params.cluster_depth_dependent);
  pcl::OrganizedConnectedComponentSegmentation<Point, pcl::Label> components(comparator);
  components.setInputCloud(input);
  pcl::PointCloud<pcl::Label> component_labels;
  std::vector<pcl::PointIndices> component_indices;
  components.segment(component_labels, component_indices);
  for (const auto& c : component_indices) {
    // A component is all candidates or a single other pixel (the comparator never joins those).
    if (c.indices.empty() || !is_candidate[c.indices[0]]) continue;
    if (static_cast<int>(c.indices.size()) < params.min_cluster_points) continue;
    out.clusters.emplace_back(c.indices.begin(), c.indices.end());
  }
  OrderClusters(&out.clusters);
  out.cluster_ms = ElapsedMs(t0);
  return out;
}

}  // namespace perceptbench
