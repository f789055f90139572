#include "experiments/families/p01_cvfh/osd_segmenters.h"

#include <algorithm>
#include <array>
#include <utility>

#include "experiments/families/spec_readers.h"

namespace perceptbench::experiments {
namespace {

constexpr std::array<std::pair<OsdSegmenterKind, const char*>, 3> kSegmenterNames = {{
    {OsdSegmenterKind::kEuclidean, "p01_tabletop_segmentation"},
    {OsdSegmenterKind::kOrganized, "pcl_organized_segmentation"},
    {OsdSegmenterKind::kLccp, "pcl_lccp_segmentation"},
}};

/// An `organized_segmentation:` block over the defaults, then validated.
Status ReadOrganizedParams(const ConfigNode& node, OrganizedSegmentationParams* p) {
  PB_RETURN_IF_ERROR(node.Read("normal_max_depth_change", &p->normal_max_depth_change));
  PB_RETURN_IF_ERROR(node.Read("normal_smoothing_px", &p->normal_smoothing_px));
  PB_RETURN_IF_ERROR(node.Read("plane_min_inliers", &p->plane_min_inliers));
  PB_RETURN_IF_ERROR(node.Read("plane_angular_deg", &p->plane_angular_deg));
  PB_RETURN_IF_ERROR(node.Read("plane_distance_m", &p->plane_distance_m));
  PB_RETURN_IF_ERROR(node.Read("plane_max_curvature", &p->plane_max_curvature));
  PB_RETURN_IF_ERROR(node.Read("edge_aware", &p->edge_aware));
  PB_RETURN_IF_ERROR(node.Read("refine", &p->refine));
  PB_RETURN_IF_ERROR(node.Read("cluster_distance_m", &p->cluster_distance_m));
  PB_RETURN_IF_ERROR(node.Read("cluster_depth_dependent", &p->cluster_depth_dependent));
  PB_RETURN_IF_ERROR(node.Read("min_cluster_points", &p->min_cluster_points));
  const Status valid = p->Validate();
  return valid.ok() ? valid : node.Error(valid.message());
}

/// An `lccp_segmentation:` block over the defaults, then validated.
Status ReadLccpParams(const ConfigNode& node, LccpSegmentationParams* p) {
  PB_RETURN_IF_ERROR(node.Read("voxel_resolution_m", &p->voxel_resolution_m));
  PB_RETURN_IF_ERROR(node.Read("seed_resolution_m", &p->seed_resolution_m));
  PB_RETURN_IF_ERROR(node.Read("color_importance", &p->color_importance));
  PB_RETURN_IF_ERROR(node.Read("spatial_importance", &p->spatial_importance));
  PB_RETURN_IF_ERROR(node.Read("normal_importance", &p->normal_importance));
  PB_RETURN_IF_ERROR(node.Read("single_camera_transform", &p->single_camera_transform));
  PB_RETURN_IF_ERROR(node.Read("refine_iterations", &p->refine_iterations));
  PB_RETURN_IF_ERROR(node.Read("concavity_tolerance_deg", &p->concavity_tolerance_deg));
  PB_RETURN_IF_ERROR(node.Read("smoothness_check", &p->smoothness_check));
  PB_RETURN_IF_ERROR(node.Read("smoothness_threshold", &p->smoothness_threshold));
  PB_RETURN_IF_ERROR(node.Read("k_factor", &p->k_factor));
  PB_RETURN_IF_ERROR(node.Read("sanity_check", &p->sanity_check));
  PB_RETURN_IF_ERROR(node.Read("min_segment_size", &p->min_segment_size));
  PB_RETURN_IF_ERROR(node.Read("min_cluster_points", &p->min_cluster_points));
  const Status valid = p->Validate();
  return valid.ok() ? valid : node.Error(valid.message());
}

}  // namespace

const char* OsdSegmenterName(OsdSegmenterKind kind) {
  for (const auto& [k, name] : kSegmenterNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

bool OsdSegmenterNeedsOrganized(OsdSegmenterKind kind) { return kind == OsdSegmenterKind::kOrganized; }

Result<OsdSegmenters> ReadOsdSegmenters(const ConfigNode& root) {
  OsdSegmenters out;
  if (auto seg = root.OptionalChild("segmentation")) PB_RETURN_IF_ERROR(ReadTabletopSegmentationParams(*seg, &out.table));
  if (auto node = root.OptionalChild("organized_segmentation")) PB_RETURN_IF_ERROR(ReadOrganizedParams(*node, &out.organized));
  if (auto node = root.OptionalChild("lccp_segmentation")) PB_RETURN_IF_ERROR(ReadLccpParams(*node, &out.lccp));
  const auto list = root.OptionalChild("segmenters");
  if (!list) {
    out.kinds = {OsdSegmenterKind::kEuclidean};
    return out;
  }
  PB_ASSIGN_OR_RETURN(const std::vector<ConfigNode> items, list->Elements());
  if (items.empty()) return list->Error("name at least one segmenter");
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(const std::string name, item.AsString());
    const auto it = std::find_if(kSegmenterNames.begin(), kSegmenterNames.end(),
                                 [&](const auto& entry) { return name == entry.second; });
    if (it == kSegmenterNames.end()) {
      std::string valid;
      for (const auto& [k, n] : kSegmenterNames) valid += (valid.empty() ? "" : " | ") + std::string(n);
      return item.Error("unknown segmenter '" + name + "' (expected " + valid + ")");
    }
    if (std::find(out.kinds.begin(), out.kinds.end(), it->first) != out.kinds.end()) {
      return item.Error("segmenter '" + name + "' is listed twice");
    }
    out.kinds.push_back(it->first);
  }
  return out;
}

Result<TabletopSegmentation> RunOsdSegmenter(OsdSegmenterKind kind, const OsdSegmenters& segmenters,
                                             const pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
  switch (kind) {
    case OsdSegmenterKind::kEuclidean:
      return SegmentTabletop(cloud, segmenters.table);
    case OsdSegmenterKind::kOrganized:
      return SegmentOrganized(cloud, segmenters.table, segmenters.organized);
    case OsdSegmenterKind::kLccp:
      return SegmentLccp(cloud, segmenters.table, segmenters.lccp);
  }
  return InvalidInput("RunOsdSegmenter: unknown segmenter");
}

}  // namespace perceptbench::experiments
