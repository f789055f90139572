// The segmenters the p01_osd_segmentation family compares on the mOSD scenes, read from the
// experiment file: `segmenters:` (default [p01_tabletop_segmentation], p01's own), each name being the
// rows' method column, with the blocks their params come from:
//   p01_tabletop_segmentation   dominant plane + Euclidean clusters (tabletop_segmentation.h), `segmentation:`
//   pcl_organized_segmentation  integral-image normals + organized multi-plane + connected components
//                               (organized_segmentation.h), `organized_segmentation:`
//   pcl_lccp_segmentation       supervoxels + LCCP above the plane (lccp_segmentation.h), `lccp_segmentation:`
// The `segmentation:` block also sets the other two's height band above the plane (and LCCP's plane),
// so every segmenter removes the table alike.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/spec/config_node.h"
#include "methods/common/lccp_segmentation.h"
#include "methods/common/organized_segmentation.h"
#include "methods/common/tabletop_segmentation.h"

namespace perceptbench::experiments {

enum class OsdSegmenterKind { kEuclidean, kOrganized, kLccp };

struct OsdSegmenters {
  TabletopSegmentationParams table;       // `segmentation:`
  OrganizedSegmentationParams organized;  // `organized_segmentation:`
  LccpSegmentationParams lccp;            // `lccp_segmentation:`
  std::vector<OsdSegmenterKind> kinds;    // `segmenters:`, in the file's order
};

/// The rows' method column of a segmenter (the name the file lists it by).
const char* OsdSegmenterName(OsdSegmenterKind kind);

/// True for a segmenter that needs an organized cloud (a scene without an image grid is skipped).
bool OsdSegmenterNeedsOrganized(OsdSegmenterKind kind);

/// Reads `segmenters:` and the three params blocks of `root`; an unknown or repeated name, or a bad
/// value, is an error at its file position.
Result<OsdSegmenters> ReadOsdSegmenters(const ConfigNode& root);

/// Segments `cloud` with one of the segmenters.
Result<TabletopSegmentation> RunOsdSegmenter(OsdSegmenterKind kind, const OsdSegmenters& segmenters,
                                             const pcl::PointCloud<pcl::PointXYZRGB>& cloud);

}  // namespace perceptbench::experiments
