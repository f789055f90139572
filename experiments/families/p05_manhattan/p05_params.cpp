// The "p05_manhattan" family's experiment keys (p05_manhattan.h lists them).
#include <cstdio>

#include "experiments/families/p05_manhattan/p05_family.h"
#include "experiments/families/params_block.h"

namespace perceptbench::experiments::p05fam {
namespace {

Status ReadSensor(const ConfigNode& root, P05Params* p) {
  PB_RETURN_IF_ERROR(ReadP05Sensor(root, &p->sensor));
  return UpdateParamsBlock(root.OptionalChild("normals"), &p->normals);
}

Status ReadMsac(const ConfigNode& root, P05Params* p) {
  auto msac = root.OptionalChild("msac");
  if (!msac) return Status::Ok();
  // T in (0, 30] degrees and the multiplier >= 1 (ScoringParams); the lower bound of T is the
  // smallest positive double the reader's inclusive range can state.
  PB_RETURN_IF_ERROR(msac->Read("threshold_deg", &p->scoring.threshold_deg, 1e-9, 30.0));
  PB_RETURN_IF_ERROR(msac->Read("outlier_multiplier", &p->scoring.outlier_multiplier, 1.0, 1e6));
  PB_RETURN_IF_ERROR(msac->Read("min_n2_norm_m", &p->min_n2_norm_m, 0.0, 10.0));
  return msac->Read("min_valid_pixels", &p->min_valid_pixels, 3, 100000000);
}

Status ReadBudgets(const ConfigNode& root, P05Params* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode list, root.Child("budgets"));
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, list.Elements());
  if (items.empty()) return list.Error("list at least one budget");
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(long long k, item.AsInt(1, 1000000));
    if (!p->budgets.empty() && k <= p->budgets.back()) {
      return item.Error("budgets must be strictly ascending: " + std::to_string(k) + " after " +
                        std::to_string(p->budgets.back()));
    }
    p->budgets.push_back(int(k));
  }
  return Status::Ok();
}

Status ReadScorers(const ConfigNode& root, P05Params* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode list, root.Child("scorers"));
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, list.Elements());
  if (items.empty()) return list.Error("list at least one scorer");
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(std::string name, item.AsString());
    std::string valid;
    bool known = false;
    for (const auto& [scorer, scorer_name] : p05::EnumNames(p05::Scorer{})) {
      valid += std::string(valid.empty() ? "" : ", ") + scorer_name;
      if (name != scorer_name) continue;
      known = true;
      for (p05::Scorer s : p->scorers) {
        if (s == scorer) return item.Error("duplicate scorer '" + name + "'");
      }
      p->scorers.push_back(scorer);
    }
    if (!known) return item.Error("unknown scorer '" + name + "'; valid: " + valid);
  }
  return Status::Ok();
}

Status ReadClutter(const ConfigNode& root, P05Params* p) {
  auto clutter = root.OptionalChild("clutter");
  if (!clutter) return Status::Ok();
  p->clutter.enabled = true;
  // The box's yaw is drawn off the building's axes (worlds::PlaceOffAxisBox), which are the room's frame
  // only in Manhattan buildings.
  for (const odometry::SequenceSpec& s : p->sequences) {
    if (!s.building.IsManhattan()) {
      return clutter->Error("clutter boxes need Manhattan tours; sequence '" + s.name + "' has cross walls at " +
                            std::to_string(s.building.cross_wall_angle_deg) + " deg");
    }
  }
  // Up to 90 %: a box that fills the whole view leaves no room frame to find.
  PB_RETURN_IF_ERROR(clutter->Read("box_share", &p->clutter.box_share, 0.0, 0.9));
  return UpdateParamsBlock(clutter->OptionalChild("box"), &p->clutter.box);
}

}  // namespace

std::string ScorerName(p05::Scorer s) {
  for (const auto& [scorer, name] : p05::EnumNames(p05::Scorer{})) {
    if (scorer == s) return name;
  }
  return "?";
}

std::string BudgetKey(int budget) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%05d", budget);
  return buffer;
}

Status ReadP05Params(const ExperimentSpec& spec, P05Params* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(odometry::ReadSequences(root, spec.seed, &p->sequences));
  PB_RETURN_IF_ERROR(ReadSensor(root, p));
  PB_RETURN_IF_ERROR(ReadMsac(root, p));
  PB_RETURN_IF_ERROR(ReadBudgets(root, p));
  PB_RETURN_IF_ERROR(ReadScorers(root, p));
  PB_RETURN_IF_ERROR(ReadClutter(root, p));
  PB_RETURN_IF_ERROR(root.Read("seeds", &p->seeds, 1, 1000));
  return root.Read("share_deg", &p->share_deg, 1e-6, 90.0);
}

}  // namespace perceptbench::experiments::p05fam
