#include "datasets/real/osd.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_files.h"
#include "datasets/real/card_json_internal.h"
#include "datasets/real/cards.h"

namespace perceptbench {

namespace fs = std::filesystem;

uint32_t OsdCard::MergedLabel(uint32_t raw) const {
  if (raw == nan_label) return nan_label;
  if (raw >= table_first && raw <= table_last) return table_merged_label;
  return raw / part_divisor;
}

namespace {

Status ReadLabelScheme(const card_internal::CardReader& r, const std::string& path, OsdCard* c) {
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
  c->nan_label = nan_label;
  c->table_first = table_first;
  c->table_last = table_last;
  c->part_divisor = divisor;
  c->table_merged_label = table_merged;
  c->first_object_merged_label = first_object;
  return Status::Ok();
}

Status ReadCardSceneTypes(const card_internal::CardReader& r, const std::string& path, OsdCard* c) {
  PB_ASSIGN_OR_RETURN(const card_internal::CardReader types, r.Object("scene_types"));
  for (const std::string& split : c->splits) {
    PB_ASSIGN_OR_RETURN(const size_t n, types.ArraySize(split));
    for (size_t i = 0; i < n; ++i) {
      PB_ASSIGN_OR_RETURN(const card_internal::CardReader t, types.Element(split, i));
      OsdSceneTypeRange range;
      PB_ASSIGN_OR_RETURN(range.name, t.String("name"));
      PB_ASSIGN_OR_RETURN(range.first, t.Int("first"));
      PB_ASSIGN_OR_RETURN(range.last, t.Int("last"));
      if (range.last < range.first) {
        return InvalidInput(path + ": scene_types." + split + "[" + std::to_string(i) + "]: last < first");
      }
      c->scene_types[split].push_back(range);
    }
  }
  return Status::Ok();
}

std::string SnakeCase(const std::string& name) {
  std::string id;
  for (char ch : name) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) {
      id += c;
    } else if (!id.empty() && id.back() != '_') {
      id += '_';
    }
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  return id;
}

}  // namespace

Result<OsdCard> LoadOsdCard(const std::string& path_in) {
  const std::string path = path_in.empty() ? DatasetCardPath("osd.json") : path_in;
  PB_ASSIGN_OR_RETURN(const nlohmann::json j, card_internal::ParseCard(path));
  card_internal::CardReader r(j, path);
  OsdCard c;
  PB_ASSIGN_OR_RETURN(c.name, r.String("name"));
  PB_ASSIGN_OR_RETURN(c.data_path, r.String("data_path"));
  PB_ASSIGN_OR_RETURN(c.readme, r.String("readme"));
  PB_ASSIGN_OR_RETURN(c.splits, r.StringArray("splits"));
  PB_ASSIGN_OR_RETURN(c.file_extension, r.String("file_extension"));
  PB_ASSIGN_OR_RETURN(c.width, r.Int("width"));
  PB_ASSIGN_OR_RETURN(c.height, r.Int("height"));
  if (c.splits.empty()) return InvalidInput(path + ": splits: list at least one");
  PB_RETURN_IF_ERROR(ReadLabelScheme(r, path, &c));
  PB_RETURN_IF_ERROR(ReadCardSceneTypes(r, path, &c));
  return c;
}

OsdSceneTypeRanges ParseOsdReadmeSceneTypes(const std::string& text, const std::vector<std::string>& splits) {
  // "  - learn  0-16 => Boxes", possibly quoted with "> ".
  static const std::regex kLine(R"(^[\s>*-]*([A-Za-z]+)\s+(\d+)\s*-\s*(\d+)\s*=>\s*(.*\S)\s*$)");
  OsdSceneTypeRanges out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, kLine)) continue;
    const std::string split = m[1].str();
    if (std::find(splits.begin(), splits.end(), split) == splits.end() || m[2].length() > 6 || m[3].length() > 6) continue;
    OsdSceneTypeRange range{SnakeCase(m[4].str()), std::stoi(m[2].str()), std::stoi(m[3].str())};
    if (range.name.empty() || range.last < range.first) continue;
    out[split].push_back(range);
  }
  return out;
}

Result<OsdSceneTypeRanges> ReadOsdSceneTypes(const std::string& dir, const OsdCard& card,
                                             std::map<std::string, std::string>* source) {
  const std::string readme = (fs::path(dir) / card.readme).string();
  OsdSceneTypeRanges from_readme;
  if (fs::exists(readme)) {
    PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(readme));
    RecordDataFileRead(readme);
    from_readme = ParseOsdReadmeSceneTypes(text, card.splits);
  }
  OsdSceneTypeRanges types;
  for (const std::string& split : card.splits) {
    const bool own = from_readme.count(split) > 0;
    types[split] = own ? from_readme.at(split) : (card.scene_types.count(split) ? card.scene_types.at(split)
                                                                               : std::vector<OsdSceneTypeRange>{});
    if (source != nullptr) (*source)[split] = own ? readme : DatasetCardPath("osd.json");
  }
  return types;
}

std::string OsdSceneType(const OsdSceneTypeRanges& types, const std::string& split, int index) {
  const auto it = types.find(split);
  if (it == types.end()) return "";
  for (const auto& r : it->second) {
    if (index >= r.first && index <= r.last) return r.name;
  }
  return "";
}

Result<std::vector<OsdSceneInfo>> ListOsdScenes(const std::string& dir_in, const std::string& split,
                                                const OsdSceneTypeRanges& types, const OsdCard& card) {
  const std::string dir = (fs::path(dir_in) / split).string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return NotFound(dir + ": no such directory");
  const std::string& prefix = split;
  const std::string& ext = card.file_extension;
  std::vector<OsdSceneInfo> out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.size() <= prefix.size() + ext.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0) {
      continue;
    }
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    OsdSceneInfo info;
    info.split = split;
    info.index = std::stoi(digits);
    info.path = e.path().string();
    info.type = OsdSceneType(types, split, info.index);
    if (info.type.empty()) {
      return InvalidInput(info.path + ": scene index " + std::to_string(info.index) + " is outside every " + split +
                          " scene-type range (the database's " + card.readme + ", else card '" + card.name + "')");
    }
    out.push_back(info);
  }
  if (ec) return IoError(dir + ": cannot list: " + ec.message());
  std::sort(out.begin(), out.end(), [](const OsdSceneInfo& a, const OsdSceneInfo& b) { return a.index < b.index; });
  return out;
}

Result<OsdScene> LoadOsdScene(const OsdSceneInfo& info, const OsdCard& card, bool allow_unorganized) {
  OsdScene s;
  s.info = info;
  PB_ASSIGN_OR_RETURN(s.cloud, LoadCloud(info.path));
  s.organized = s.cloud.height > 1;
  if (s.organized && (s.cloud.width != uint32_t(card.width) || s.cloud.height != uint32_t(card.height))) {
    return InvalidInput(info.path + ": cloud is " + std::to_string(s.cloud.width) + "x" +
                        std::to_string(s.cloud.height) + ", card '" + card.name + "' says " +
                        std::to_string(card.width) + "x" + std::to_string(card.height));
  }
  if (!s.organized && !allow_unorganized) {
    return InvalidInput(info.path + ": cloud is unorganized (" + std::to_string(s.cloud.width) +
                        " x 1); this use needs the card's " + std::to_string(card.width) + "x" +
                        std::to_string(card.height) + " image grid");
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
