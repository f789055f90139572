// The modified Object Segmentation Database (mOSD, Richtsfeld et al.; ../shared/data/osd): real
// Kinect v1 table-top scenes with per-point ground-truth labels. Facts about the data set (file
// names, size, label scheme, scene-type ranges) come from the card datasets/real/cards/osd.json,
// read at run time; nothing here hard-codes them.
//
// Label scheme (osd/README.md): 0 = NaN point, 1-9 = parts of the supporting table,
// 10k .. 10k+9 = parts of object k-1 (20-29 the 1st object). Per-object ("merged") labels: map 2-9
// to 1, divide the rest by 10; merged 1 = table, merged m >= 2 = object m-1 (1-based).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/status.h"

namespace perceptbench {

struct OsdSceneTypeRange {
  std::string name;  // e.g. "boxes"
  int first = 0;     // inclusive scene index range
  int last = 0;
};

/// The parsed card.
struct OsdCard {
  std::string name;
  std::string data_path;       // relative to the data root, e.g. "osd/learn"
  std::string file_prefix;     // "learn" -> learn<index>.pcd
  std::string file_extension;  // ".pcd"
  int width = 0;
  int height = 0;
  uint32_t nan_label = 0;
  uint32_t table_first = 1;
  uint32_t table_last = 9;
  uint32_t part_divisor = 10;
  uint32_t table_merged_label = 1;
  uint32_t first_object_merged_label = 2;
  std::vector<OsdSceneTypeRange> scene_types;
  std::vector<int> scenes_present;  // the indices this copy of the data holds

  /// Scene type of an index, or "" when no range covers it.
  std::string SceneType(int index) const;
  /// Merged label of a raw label (see the file comment).
  uint32_t MergedLabel(uint32_t raw) const;
};

/// Reads a card; with no argument, datasets/real/cards/osd.json of this source tree.
Result<OsdCard> LoadOsdCard(const std::string& path = "");

struct OsdSceneInfo {
  int index = 0;       // the original numbering (learn<index>.pcd)
  std::string type;    // from the card's scene_types
  std::string path;
};

/// The scenes in `dir` (files <prefix><index><ext>), ascending by index. Files that do not match the
/// pattern are ignored; an index outside every scene-type range is an error naming the file.
Result<std::vector<OsdSceneInfo>> ListOsdScenes(const std::string& dir, const OsdCard& card);

/// One object's ground-truth segment.
struct OsdObjectSegment {
  int object = 0;               // 1-based object number (merged label - 1)
  uint32_t merged_label = 0;
  std::vector<uint32_t> part_labels;  // raw labels that make it up, ascending (e.g. {20, 21})
  std::vector<int> indices;     // point indices into the organized cloud (row-major), ascending
};

struct OsdScene {
  OsdSceneInfo info;
  LoadedCloud cloud;                    // organized width x height, raw labels in PointXYZRGBL::label
  std::vector<uint32_t> merged_labels;  // per point: 0 NaN, 1 table, m >= 2 object m-1
  std::vector<int> table_indices;       // finite points labelled table
  std::vector<OsdObjectSegment> objects;  // ascending by object number
  size_t nan_points = 0;                // points with a non-finite coordinate
  /// Points whose label disagrees with their validity: finite with label 0, or non-finite with a
  /// non-zero label. Such points belong to no segment. (Expected 0 for the mOSD files.)
  size_t inconsistent_points = 0;
};

/// Loads a scene and builds its segments. Errors name the file (size or fields not as the card says,
/// malformed file).
Result<OsdScene> LoadOsdScene(const OsdSceneInfo& info, const OsdCard& card);

}  // namespace perceptbench
