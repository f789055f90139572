#include "datasets/real/osd.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "datasets/core/atomic_file.h"
#include "datasets/real/card_json_internal.h"
#include "datasets/real/cards.h"

namespace perceptbench {

namespace fs = std::filesystem;

std::string OsdCard::SceneType(int index) const {
  for (const auto& r : scene_types) {
    if (index >= r.first && index <= r.last) return r.name;
  }
  return "";
}

uint32_t OsdCard::MergedLabel(uint32_t raw) const {
  if (raw == nan_label) return nan_label;
  if (raw >= table_first && raw <= table_last) return table_merged_label;
  return raw / part_divisor;
}

Result<OsdCard> LoadOsdCard(const std::string& path_in) {
  const std::string path = path_in.empty() ? DatasetCardPath("osd.json") : path_in;
  PB_ASSIGN_OR_RETURN(const nlohmann::json j, card_internal::ParseCard(path));
  card_internal::CardReader r(j, path);
  OsdCard c;
  PB_ASSIGN_OR_RETURN(c.name, r.String("name"));
  PB_ASSIGN_OR_RETURN(c.data_path, r.String("data_path"));
  PB_ASSIGN_OR_RETURN(c.file_prefix, r.String("file_prefix"));
  PB_ASSIGN_OR_RETURN(c.file_extension, r.String("file_extension"));
  PB_ASSIGN_OR_RETURN(c.width, r.Int("width"));
  PB_ASSIGN_OR_RETURN(c.height, r.Int("height"));
  PB_ASSIGN_OR_RETURN(const card_internal::CardReader ls, r.Object("label_scheme"));
  PB_ASSIGN_OR_RETURN(const int nan_label, ls.Int("nan_label"));
  PB_ASSIGN_OR_RETURN(const int table_first, ls.Int("table_first"));
  PB_ASSIGN_OR_RETURN(const int table_last, ls.Int("table_last"));
  PB_ASSIGN_OR_RETURN(const int divisor, ls.Int("part_divisor"));
  PB_ASSIGN_OR_RETURN(const int table_merged, ls.Int("table_merged_label"));
  PB_ASSIGN_OR_RETURN(const int first_object, ls.Int("first_object_merged_label"));
  if (nan_label < 0 || table_first < 1 || table_last < table_first || divisor < 2 || table_merged < 1 ||
      first_object <= table_merged) {
    return InvalidInput(path + ": label_scheme: inconsistent values");
  }
  c.nan_label = nan_label;
  c.table_first = table_first;
  c.table_last = table_last;
  c.part_divisor = divisor;
  c.table_merged_label = table_merged;
  c.first_object_merged_label = first_object;
  PB_ASSIGN_OR_RETURN(const size_t n_types, r.ArraySize("scene_types"));
  for (size_t i = 0; i < n_types; ++i) {
    PB_ASSIGN_OR_RETURN(const card_internal::CardReader t, r.Element("scene_types", i));
    OsdSceneTypeRange range;
    PB_ASSIGN_OR_RETURN(range.name, t.String("name"));
    PB_ASSIGN_OR_RETURN(range.first, t.Int("first"));
    PB_ASSIGN_OR_RETURN(range.last, t.Int("last"));
    if (range.last < range.first) return InvalidInput(path + ": scene_types[" + std::to_string(i) + "]: last < first");
    c.scene_types.push_back(range);
  }
  PB_ASSIGN_OR_RETURN(c.scenes_present, r.IntArray("scenes_present"));
  return c;
}

Result<std::vector<OsdSceneInfo>> ListOsdScenes(const std::string& dir, const OsdCard& card) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return NotFound(dir + ": no such directory");
  std::vector<OsdSceneInfo> out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.size() <= card.file_prefix.size() + card.file_extension.size() ||
        name.compare(0, card.file_prefix.size(), card.file_prefix) != 0 ||
        name.compare(name.size() - card.file_extension.size(), card.file_extension.size(), card.file_extension) != 0) {
      continue;
    }
    const std::string digits = name.substr(card.file_prefix.size(),
                                           name.size() - card.file_prefix.size() - card.file_extension.size());
    if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    OsdSceneInfo info;
    info.index = std::stoi(digits);
    info.path = e.path().string();
    info.type = card.SceneType(info.index);
    if (info.type.empty()) {
      return InvalidInput(info.path + ": scene index " + std::to_string(info.index) +
                          " is outside every scene_types range of card '" + card.name + "'");
    }
    out.push_back(info);
  }
  if (ec) return IoError(dir + ": cannot list: " + ec.message());
  std::sort(out.begin(), out.end(), [](const OsdSceneInfo& a, const OsdSceneInfo& b) { return a.index < b.index; });
  return out;
}

Result<OsdScene> LoadOsdScene(const OsdSceneInfo& info, const OsdCard& card) {
  OsdScene s;
  s.info = info;
  PB_ASSIGN_OR_RETURN(s.cloud, LoadCloud(info.path));
  if (s.cloud.width != uint32_t(card.width) || s.cloud.height != uint32_t(card.height)) {
    return InvalidInput(info.path + ": cloud is " + std::to_string(s.cloud.width) + "x" +
                        std::to_string(s.cloud.height) + ", card '" + card.name + "' says " +
                        std::to_string(card.width) + "x" + std::to_string(card.height));
  }
  if (!s.cloud.fields.label) return InvalidInput(info.path + ": no 'label' field (not an OSD ground-truth cloud)");
  const auto& cloud = *s.cloud.cloud;
  s.merged_labels.resize(cloud.size());
  std::map<uint32_t, OsdObjectSegment> objects;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    const uint32_t merged = card.MergedLabel(p.label);
    if (!finite) ++s.nan_points;
    if (finite != (p.label != card.nan_label)) {
      ++s.inconsistent_points;
      s.merged_labels[i] = card.nan_label;
      continue;
    }
    s.merged_labels[i] = merged;
    if (!finite) continue;
    if (merged == card.table_merged_label) {
      s.table_indices.push_back(static_cast<int>(i));
    } else if (merged >= card.first_object_merged_label) {
      OsdObjectSegment& seg = objects[merged];
      seg.merged_label = merged;
      seg.object = static_cast<int>(merged - card.first_object_merged_label) + 1;
      seg.indices.push_back(static_cast<int>(i));
      if (std::find(seg.part_labels.begin(), seg.part_labels.end(), p.label) == seg.part_labels.end()) {
        seg.part_labels.push_back(p.label);
      }
    }
  }
  for (auto& [label, seg] : objects) {
    std::sort(seg.part_labels.begin(), seg.part_labels.end());
    s.objects.push_back(std::move(seg));
  }
  return s;
}

}  // namespace perceptbench
