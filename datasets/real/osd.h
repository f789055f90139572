// The modified Object Segmentation Database (mOSD, Richtsfeld et al.; <data root>/osd): real Kinect v1
// table-top scenes with per-point ground-truth labels, as the database is published: a folder with
// README.md and one sub-folder per split (learn/learn<N>.pcd, test/test<N>.pcd). The scene list comes
// from the file names present, the scene types from the README's lines ("learn 0-16 => Boxes",
// "test 55-65 => Complex Scene"); the card datasets/real/cards/osd.json holds the file layout, the
// cloud size, the label scheme and the README's ranges as the fallback for a folder without them.
//
// Label scheme (osd/README.md): 0 = NaN point, 1-9 = parts of the supporting table,
// 10k .. 10k+9 = parts of object k-1 (20-29 the 1st object). Per-object ("merged") labels: map 2-9
// to 1, divide the rest by 10; merged 1 = table, merged m >= 2 = object m-1 (1-based).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/status.h"

namespace perceptbench {

struct OsdSceneTypeRange {
  std::string name;  // snake_case, e.g. "stacked_boxes"
  int first = 0;     // inclusive scene index range
  int last = 0;
};

/// The scene types of each split ("learn", "test").
using OsdSceneTypeRanges = std::map<std::string, std::vector<OsdSceneTypeRange>>;

/// The parsed card.
struct OsdCard {
  std::string name;
  std::string data_path;            // the database folder relative to the data root, e.g. "osd"
  std::string readme;               // "README.md" in that folder: the scene types
  std::vector<std::string> splits;  // {"learn", "test"}: folder <split>/, files <split><index><ext>
  std::string file_extension;       // ".pcd"
  int width = 0;                    // organized clouds are width x height
  int height = 0;
  uint32_t nan_label = 0;
  uint32_t table_first = 1;
  uint32_t table_last = 9;
  uint32_t part_divisor = 10;
  uint32_t table_merged_label = 1;
  uint32_t first_object_merged_label = 2;
  OsdSceneTypeRanges scene_types;  // used for a split the README gives no ranges for

  /// Merged label of a raw label (see the file comment).
  uint32_t MergedLabel(uint32_t raw) const;
};

/// Reads a card; with no argument, datasets/real/cards/osd.json of this source tree.
Result<OsdCard> LoadOsdCard(const std::string& path = "");

/// Ranges of lines "<split> <first>-<last> => <Type Name>" of a README text (leading '>', '-' and
/// spaces allowed; names become snake_case: "Complex Scene" -> "complex_scene"), for the given splits.
OsdSceneTypeRanges ParseOsdReadmeSceneTypes(const std::string& text, const std::vector<std::string>& splits);

/// The scene types of the database folder `dir`: its README's ranges, split by split, else the card's.
/// `source` (optional) receives, per split, the file the ranges came from.
Result<OsdSceneTypeRanges> ReadOsdSceneTypes(const std::string& dir, const OsdCard& card,
                                             std::map<std::string, std::string>* source = nullptr);

/// Scene type of an index of a split, or "" when no range covers it.
std::string OsdSceneType(const OsdSceneTypeRanges& types, const std::string& split, int index);

struct OsdSceneInfo {
  std::string split;   // "learn" or "test"
  int index = 0;       // the original numbering (<split><index>.pcd)
  std::string type;    // from the scene types
  std::string path;
  /// "learn12", "test3".
  std::string Name() const { return split + std::to_string(index); }
};

/// The scenes of `split` in the database folder `dir` (files <dir>/<split>/<split><index><ext>),
/// ascending by index. Files that do not match the pattern are ignored; NotFound when the split's
/// folder does not exist; an index outside every scene-type range is an error naming the file.
Result<std::vector<OsdSceneInfo>> ListOsdScenes(const std::string& dir, const std::string& split,
                                                const OsdSceneTypeRanges& types, const OsdCard& card);

/// One object's ground-truth segment.
struct OsdObjectSegment {
  int object = 0;               // 1-based object number (merged label - 1)
  uint32_t merged_label = 0;
  std::vector<uint32_t> part_labels;  // raw labels that make it up, ascending (e.g. {20, 21})
  std::vector<int> indices;     // point indices into the cloud (organized: row-major), ascending
};

struct OsdScene {
  OsdSceneInfo info;
  LoadedCloud cloud;                    // width x height, raw labels in PointXYZRGBL::label
  bool organized = true;                // false: an unorganized cloud (height 1), see LoadOsdScene
  std::vector<uint32_t> merged_labels;  // per point: 0 NaN, 1 table, m >= 2 object m-1
  std::vector<int> table_indices;       // finite points labelled table
  std::vector<OsdObjectSegment> objects;  // ascending by object number
  size_t nan_points = 0;                // points with a non-finite coordinate
  /// Points whose label disagrees with their validity: finite with label 0, or non-finite with a
  /// non-zero label. Such points belong to no segment. (Expected 0 for the mOSD files.)
  size_t inconsistent_points = 0;
};

/// Loads a scene and builds its segments. An organized cloud must be the card's width x height; an
/// unorganized one (height 1; two published test scenes are) is accepted when `allow_unorganized`
/// (for uses that do not need the image grid), else it is an error saying so. Errors name the file.
Result<OsdScene> LoadOsdScene(const OsdSceneInfo& info, const OsdCard& card, bool allow_unorganized = false);

}  // namespace perceptbench
