// The trials of the "p01_osd_segmentation" family (osd_segmentation.h): which mOSD scenes it runs
// on, from the `split:` and `scenes:` keys and the scenes present in the data root.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/real/osd.h"
#include "experiments/spec/config_node.h"

namespace perceptbench::experiments {

/// The trials: the scenes of the selected split(s) found in the data root, or the listed ones.
struct OsdPlan {
  std::vector<OsdSceneInfo> scenes;            // path empty when the split's data is absent
  std::map<std::string, std::string> missing;  // per split whose data is absent: the missing path
};

/// `split: learn | test | all` (default learn) and `scenes:` (indices of the one split, or names such
/// as test12) of `root`: the listed scenes (each must exist when its split's data is present) or every
/// scene of the splits in the data root, plus one skipped trial per split whose data is absent.
/// Errors at the key (file:line:col), before any work.
Result<OsdPlan> PlanOsdScenes(const ConfigNode& root, const OsdCard& card);

}  // namespace perceptbench::experiments
