#include "methods/common/lccp_segmentation.h"

#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <map>
#include <string>

namespace perceptbench {
namespace {
using Clock = std::chrono::steady_clock;
using Point = pcl::PointXYZRGB;
}  // namespace

Status LccpSegmentationParams::Validate() const {
  auto bad = [](const std::string& f, const std::string& why) {
    return InvalidInput("LccpSegmentationParams." + f + ": " + why);
  };
  if (!(voxel_resolution_m > 0 && voxel_resolution_m < 1)) return bad("voxel_resolution_m", "must be in (0, 1)");
  if (!(seed_resolution_m >= voxel_resolution_m && seed_resolution_m < 10)) {
    return bad("seed_resolution_m", "must be in [voxel_resolution_m, 10)");
  }
  if (!(color_importance >= 0)) return bad("color_importance", "must be >= 0");
  if (!(spatial_importance >= 0)) return bad("spatial_importance", "must be >= 0");
  if (!(normal_importance >= 0)) return bad("normal_importance", "must be >= 0");
  if (refine_iterations < 0 || refine_iterations > 100) return bad("refine_iterations", "must be in [0, 100]");
  if (!(concavity_tolerance_deg >= 0 && concavity_tolerance_deg < 180)) {
    return bad("concavity_tolerance_deg", "must be in [0, 180)");
  }
  if (!(smoothness_threshold >= 0)) return bad("smoothness_threshold", "must be >= 0");
  if (k_factor < 0 || k_factor > 1) return bad("k_factor", "must be 0 or 1");
  if (min_segment_size < 0) return bad("min_segment_size", "must be >= 0");
  if (min_cluster_points < 1) return bad("min_cluster_points", "must be >= 1");
  return Status::Ok();
}

Result<TabletopSegmentation> SegmentLccp(const pcl::PointCloud<Point>& cloud, const TabletopSegmentationParams& table,
                                         const LccpSegmentationParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_ASSIGN_OR_RETURN(const DominantPlane plane, FindDominantPlane(cloud, table));
  TabletopSegmentation out = WithPlaneStage(plane);
  const auto t0 = Clock::now();
  if (plane.above.empty()) {
    out.cluster_ms = ElapsedMs(t0);
    return out;
  }
  pcl::PointCloud<Point>::Ptr above(new pcl::PointCloud<Point>);  // unorganized: no camera transform by default
  above->reserve(plane.above.size());
  for (int i : plane.above) above->push_back(cloud[i]);
  above->is_dense = true;

  pcl::SupervoxelClustering<Point> supervoxels(static_cast<float>(params.voxel_resolution_m),
                                               static_cast<float>(params.seed_resolution_m));
  supervoxels.setUseSingleCameraTransform(params.single_camera_transform);
  supervoxels.setInputCloud(above);
  supervoxels.setColorImportance(static_cast<float>(params.color_importance));
  supervoxels.setSpatialImportance(static_cast<float>(params.spatial_importance));
  supervoxels.setNormalImportance(static_cast<float>(params.normal_importance));
  std::map<std::uint32_t, pcl::Supervoxel<Point>::Ptr> clusters;
  supervoxels.extract(clusters);
  if (params.refine_iterations > 0) supervoxels.refineSupervoxels(params.refine_iterations, clusters);
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  supervoxels.getSupervoxelAdjacency(adjacency);

  pcl::LCCPSegmentation<Point> lccp;
  lccp.setConcavityToleranceThreshold(static_cast<float>(params.concavity_tolerance_deg));
  lccp.setSanityCheck(params.sanity_check);
  lccp.setSmoothnessCheck(params.smoothness_check, static_cast<float>(params.voxel_resolution_m),
                          static_cast<float>(params.seed_resolution_m), static_cast<float>(params.smoothness_threshold));
  lccp.setKFactor(static_cast<std::uint32_t>(params.k_factor));
  lccp.setInputSupervoxels(clusters, adjacency);
  lccp.setMinSegmentSize(static_cast<std::uint32_t>(params.min_segment_size));
  lccp.segment();
  // Each point of `above` gets its supervoxel's label (0: no supervoxel), then its segment's.
  pcl::PointCloud<pcl::PointXYZL>::Ptr labels = supervoxels.getLabeledCloud();
  lccp.relabelCloud(*labels);
  if (labels->size() != above->size()) return InternalError("SegmentLccp: labelled cloud size differs from its input");
  std::map<std::uint32_t, std::vector<int>> segments;  // ordered by label: deterministic
  for (size_t k = 0; k < labels->size(); ++k) {
    const std::uint32_t label = (*labels)[k].label;
    if (label != 0) segments[label].push_back(plane.above[k]);
  }
  for (auto& [label, indices] : segments) {
    if (static_cast<int>(indices.size()) >= params.min_cluster_points) out.clusters.push_back(std::move(indices));
  }
  OrderClusters(&out.clusters);
  out.cluster_ms = ElapsedMs(t0);
  return out;
}

}  // namespace perceptbench
