// The scenes an OSD segmentation experiment runs on (osd_scene_plan.h).
#include "experiments/families/p01_cvfh/osd_scene_plan.h"

#include <algorithm>

#include "datasets/core/data_root.h"

namespace perceptbench::experiments {
namespace {

/// `split: learn | test | all` (default learn): the card's splits to read.
Result<std::vector<std::string>> ReadSplits(const ConfigNode& root, const OsdCard& card) {
  std::string split = "learn";
  PB_RETURN_IF_ERROR(root.Read("split", &split));
  if (split == "all") return card.splits;
  if (std::find(card.splits.begin(), card.splits.end(), split) != card.splits.end()) return std::vector<std::string>{split};
  std::string valid;
  for (const auto& s : card.splits) valid += s + " | ";
  return root.Child("split").value().Error("expected " + valid + "all, got '" + split + "'");
}

/// A `scenes:` entry: an index of the one split read, or a name such as "test12" (any split read).
Result<OsdSceneInfo> ReadSceneEntry(const ConfigNode& item, const std::vector<std::string>& splits) {
  OsdSceneInfo info;
  PB_ASSIGN_OR_RETURN(const std::string text, item.AsString());
  for (const std::string& split : splits) {
    const bool named = text.rfind(split, 0) == 0 && text.size() > split.size() && text.size() - split.size() <= 6 &&
                       text.find_first_not_of("0123456789", split.size()) == std::string::npos;
    if (named) info.split = split;
  }
  if (!info.split.empty()) {
    info.index = std::stoi(text.substr(info.split.size()));
    return info;
  }
  if (splits.size() != 1) return item.Error("with split: all, name scenes with their split (learn0, test12)");
  PB_ASSIGN_OR_RETURN(const long long index, item.AsInt(0, 999999));
  info.split = splits[0];
  info.index = static_cast<int>(index);
  return info;
}

/// The scenes of `split` present in the data root; a split without data is noted in plan->missing.
Result<std::vector<OsdSceneInfo>> PresentScenes(const Result<std::string>& dir, const std::string& split,
                                                const OsdSceneTypeRanges& types, const OsdCard& card,
                                                OsdPlan* plan) {
  if (!dir.ok()) {
    plan->missing[split] = dir.status().message();
    return std::vector<OsdSceneInfo>{};
  }
  auto listed = ListOsdScenes(*dir, split, types, card);
  if (listed.ok() || listed.status().code() != StatusCode::kNotFound) return listed;
  plan->missing[split] = listed.status().message();
  return std::vector<OsdSceneInfo>{};
}

}  // namespace

/// The trials: the listed scenes (each must exist when its split's data is present) or every scene of
/// the splits in the data root, plus one skipped trial per split whose data is absent.
Result<OsdPlan> PlanOsdScenes(const ConfigNode& root, const OsdCard& card) {
  PB_ASSIGN_OR_RETURN(const std::vector<std::string> splits, ReadSplits(root, card));
  OsdPlan plan;
  const Result<std::string> dir = FindDataPath(card.data_path);
  OsdSceneTypeRanges types = card.scene_types;
  if (dir.ok()) {
    auto readme_types = ReadOsdSceneTypes(*dir, card);
    if (!readme_types.ok()) return root.Error(readme_types.status().message());
    types = std::move(readme_types).value();
  }
  std::vector<OsdSceneInfo> present;
  for (const std::string& split : splits) {
    auto listed = PresentScenes(dir, split, types, card, &plan);
    if (!listed.ok()) return root.Error(listed.status().message());
    present.insert(present.end(), listed->begin(), listed->end());
  }
  const auto list = root.OptionalChild("scenes");
  if (!list) {
    plan.scenes = present;
    for (const auto& [split, why] : plan.missing) plan.scenes.push_back({split, -1, "", ""});
    if (plan.scenes.empty()) return root.Error("no " + card.name + " scenes of the selected split under " + *dir);
    return plan;
  }
  PB_ASSIGN_OR_RETURN(const std::vector<ConfigNode> items, list->Elements());
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(OsdSceneInfo info, ReadSceneEntry(item, splits));
    info.type = OsdSceneType(types, info.split, info.index);
    if (!plan.missing.count(info.split)) {
      const auto it = std::find_if(present.begin(), present.end(), [&](const OsdSceneInfo& p) {
        return p.split == info.split && p.index == info.index;
      });
      if (it == present.end()) {
        return item.Error("scene " + info.Name() + " is not in " + *dir + "/" + info.split + " (no " + info.Name() +
                          card.file_extension + ")");
      }
      info = *it;
    }
    plan.scenes.push_back(info);
  }
  return plan;
}

}  // namespace perceptbench::experiments
