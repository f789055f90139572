#include "experiments/families/spec_readers.h"

#include <algorithm>
#include <filesystem>

#include "datasets/core/data_root.h"

#include "datasets/procedural/cad_library.h"
#include "methods/common/tabletop_segmentation.h"

namespace perceptbench::experiments {

Status ReadViewSampling(const ConfigNode& node, ViewSamplingParams* views) {
  std::string kind;
  PB_RETURN_IF_ERROR(node.Read("kind", &kind));
  if (!kind.empty()) {
    auto parsed = ParseViewKind(kind);
    if (!parsed.ok()) return node.Child("kind").value().Error(parsed.status().message());
    views->kind = *parsed;
  }
  PB_RETURN_IF_ERROR(node.Read("level", &views->subdivision_level, 0, 5));
  PB_RETURN_IF_ERROR(node.Read("radius_m", &views->radius_m, 0.05, 100.0));
  PB_RETURN_IF_ERROR(node.Read("count", &views->count, 1, 100000));
  PB_RETURN_IF_ERROR(node.Read("elevation_deg", &views->elevation_deg, -89.0, 89.0));
  PB_RETURN_IF_ERROR(node.Read("yaw_offset_deg", &views->yaw_offset_deg, -360.0, 360.0));
  PB_RETURN_IF_ERROR(node.Read("min_elevation_deg", &views->min_elevation_deg, 0.0, 89.0));
  const Status valid = views->Validate();
  return valid.ok() ? valid : node.Error(valid.message());
}

Status ReadCameraSize(const ConfigNode& node, int* width, int* height) {
  PB_RETURN_IF_ERROR(node.Read("width", width, 8, 4096));
  return node.Read("height", height, 8, 4096);
}

Result<std::vector<std::string>> ReadCategories(const ConfigNode& list) {
  PB_ASSIGN_OR_RETURN(std::vector<std::string> categories, list.AsStringList());
  const auto known = procedural::CadCategories();
  PB_ASSIGN_OR_RETURN(auto elements, list.Elements());
  for (size_t i = 0; i < categories.size(); ++i) {
    if (std::find(known.begin(), known.end(), categories[i]) == known.end()) {
      return elements[i].Error("unknown category '" + categories[i] + "'");
    }
  }
  return categories;
}

Result<std::vector<std::string>> ReadDataFolderNames(const ConfigNode& list, const std::string& dataset) {
  namespace fs = std::filesystem;
  PB_ASSIGN_OR_RETURN(std::vector<std::string> names, list.AsStringList());
  const auto root = FindDataPath(dataset);
  if (!root.ok() || !fs::is_directory(*root)) return names;
  PB_ASSIGN_OR_RETURN(const std::vector<ConfigNode> items, list.Elements());
  for (size_t i = 0; i < items.size(); ++i) {
    if (fs::is_directory(fs::path(*root) / names[i])) continue;
    std::vector<std::string> there;
    for (const auto& e : fs::directory_iterator(*root)) {
      if (e.is_directory()) there.push_back(e.path().filename().string());
    }
    std::sort(there.begin(), there.end());
    std::string joined;
    for (const auto& n : there) joined += (joined.empty() ? "" : ", ") + n;
    return items[i].Error("'" + names[i] + "' is not an object in " + *root + " (objects there: " + joined + ")");
  }
  return names;
}

Status ReadTabletopSegmentationParams(const ConfigNode& node, TabletopSegmentationParams* params) {
  TabletopSegmentationParams& s = *params;
  PB_RETURN_IF_ERROR(node.Read("plane_distance_m", &s.plane_distance_m));
  PB_RETURN_IF_ERROR(node.Read("plane_max_iterations", &s.plane_max_iterations));
  PB_RETURN_IF_ERROR(node.Read("plane_fit_stride", &s.plane_fit_stride));
  PB_RETURN_IF_ERROR(node.Read("min_height_m", &s.min_height_m));
  PB_RETURN_IF_ERROR(node.Read("max_height_m", &s.max_height_m));
  PB_RETURN_IF_ERROR(node.Read("cluster_tolerance_m", &s.cluster_tolerance_m));
  PB_RETURN_IF_ERROR(node.Read("min_cluster_points", &s.min_cluster_points));
  PB_RETURN_IF_ERROR(node.Read("max_cluster_points", &s.max_cluster_points));
  const Status valid = s.Validate();
  if (!valid.ok()) return node.Error(valid.message());
  return Status::Ok();
}

}  // namespace perceptbench::experiments
