// Readers for experiment-file blocks that several task families share (views, camera, categories,
// table-top segmentation),
// so every family validates them the same way and names the same file:line:col on error.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/spec/config_node.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench {
struct TabletopSegmentationParams;  // methods/common/tabletop_segmentation.h
}  // namespace perceptbench

namespace perceptbench::experiments {

/// A views block: {kind, level, radius_m, count, elevation_deg, yaw_offset_deg}; keys absent keep *views' values.
Status ReadViewSampling(const ConfigNode& node, ViewSamplingParams* views);

/// A camera block: {width, height} in pixels (Kinect v1 field of view at that size).
Status ReadCameraSize(const ConfigNode& node, int* width, int* height);

/// A list of procedural CAD categories; an unknown name is an error at its own list element.
Result<std::vector<std::string>> ReadCategories(const ConfigNode& list);

/// A list of folder names under `<data root>/<dataset>` (e.g. YCB objects under "ycb"). When that folder
/// exists, a name that is not a sub-folder of it is an error at its list element, listing the names there;
/// when it is absent (the real data is not installed) every name is accepted and the family reports the
/// missing data at run time.
Result<std::vector<std::string>> ReadDataFolderNames(const ConfigNode& list, const std::string& dataset);

/// A `segmentation:` block (every key optional: plane_distance_m, plane_max_iterations,
/// plane_fit_stride, min_height_m, max_height_m, cluster_tolerance_m, min_cluster_points,
/// max_cluster_points) over the values already in `params`, then validated. Errors name the file
/// position. Used by the p01 table-top and mOSD families.
Status ReadTabletopSegmentationParams(const ConfigNode& node, TabletopSegmentationParams* params);

}  // namespace perceptbench::experiments
