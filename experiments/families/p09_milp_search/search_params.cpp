// The "p09_milp_search" family's experiment keys (search_planning.h lists them).
#include <algorithm>

#include "experiments/families/p09_milp_search/search_family.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p09 {
namespace {

Status ReadIntList(const ConfigNode& root, const std::string& key, int min, int max, std::vector<int>* out) {
  auto node = root.OptionalChild(key);
  if (!node) return Status::Ok();
  PB_ASSIGN_OR_RETURN(std::vector<double> values, node->AsDoubleList());
  out->clear();
  for (double v : values) {
    if (!(v >= min && v <= max && v == static_cast<int>(v))) {
      return node->Error("values are integers in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    out->push_back(static_cast<int>(v));
  }
  if (out->empty()) return node->Error("list at least one value");
  return Status::Ok();
}

Status ReadMode(const ConfigNode& root, SearchFamilyParams* p) {
  std::string mode = "solve_time";
  PB_RETURN_IF_ERROR(root.Read("mode", &mode));
  const std::vector<std::pair<std::string, SearchMode>> modes = {{"solve_time", SearchMode::kSolveTime},
                                                                 {"policies", SearchMode::kPolicies},
                                                                 {"formulations", SearchMode::kFormulations},
                                                                 {"iterative", SearchMode::kIterative}};
  for (const auto& [name, value] : modes) {
    if (mode == name) {
      p->mode = value;
      return Status::Ok();
    }
  }
  return root.Child("mode").value().Error("expected solve_time, policies, formulations or iterative, got '" +
                                          mode + "'");
}

Status ReadWorld(const ConfigNode& root, SearchFamilyParams* p) {
  auto w = root.OptionalChild("world");
  search_worlds::SearchWorldParams& s = p->world;
  if (w) {
    for (auto [key, field] : std::vector<std::pair<const char*, double*>>{
             {"width_m", &s.width_m}, {"height_m", &s.height_m}, {"resolution_m", &s.resolution_m},
             {"min_object_spacing_m", &s.min_object_spacing_m}, {"viewpoint_min_radius_m", &s.viewpoint_min_radius_m},
             {"viewpoint_max_radius_m", &s.viewpoint_max_radius_m}, {"speed_m_s", &s.speed_m_s},
             {"recognition_s", &s.recognition_s}, {"door_width_m", &s.door_width_m},
             {"obstacle_min_m", &s.obstacle_min_m}, {"obstacle_max_m", &s.obstacle_max_m}}) {
      PB_RETURN_IF_ERROR(w->Read(key, field));
    }
    for (auto [key, field] : std::vector<std::pair<const char*, int*>>{
             {"rooms_x", &s.rooms_x}, {"rooms_y", &s.rooms_y}, {"num_obstacles", &s.num_obstacles}}) {
      PB_RETURN_IF_ERROR(w->Read(key, field));
    }
  }
  if (Status valid = s.Validate(); !valid.ok()) return (w ? *w : root).Error("world." + valid.message());
  return Status::Ok();
}

Status ReadSizes(const ConfigNode& root, SearchFamilyParams* p) {
  PB_RETURN_IF_ERROR(ReadIntList(root, "objects", 1, 12, &p->objects));
  PB_RETURN_IF_ERROR(ReadIntList(root, "viewpoints", 1, 20, &p->viewpoints));
  PB_RETURN_IF_ERROR(root.Read("worlds_per_config", &p->worlds_per_config, 1, 1000));
  PB_RETURN_IF_ERROR(ReadIntList(root, "r_min", 1, 64, &p->r_min));
  PB_RETURN_IF_ERROR(root.Read("t_max_fractions", &p->t_max_fractions));
  for (double f : p->t_max_fractions) {
    if (!(f > 0 && f <= 10)) return root.Child("t_max_fractions").value().Error("values in (0, 10]");
  }
  if (p->mode == SearchMode::kIterative && p->t_max_fractions.empty()) {
    return root.Error("t_max_fractions: required by mode iterative");
  }
  PB_RETURN_IF_ERROR(root.Read("save_lp", &p->save_lp));
  return root.Read("maps", &p->maps);
}

}  // namespace

Status ReadSearchParams(const ExperimentSpec& spec, const Registries& registries, SearchFamilyParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadMode(root, p));
  PB_RETURN_IF_ERROR(ReadWorld(root, p));
  PB_RETURN_IF_ERROR(ReadSizes(root, p));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.search_planners, *m, item);
                      }));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p09
