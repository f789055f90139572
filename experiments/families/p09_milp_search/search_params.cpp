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
                                                                 {"iterative", SearchMode::kIterative},
                                                                 {"perception", SearchMode::kPerception}};
  for (const auto& [name, value] : modes) {
    if (mode == name) {
      p->mode = value;
      return Status::Ok();
    }
  }
  return root.Child("mode").value().Error("expected solve_time, policies, formulations, iterative or perception, got '" +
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

// Mode perception's keys: `perception: {views_per_viewpoint, width, ...}` (PerceptionParams) and
// `building: {categories, stand_height_m, stand_side_m, wall_height_m}` (SearchBuildingParams).
Status ReadPerception(const ConfigNode& root, SearchFamilyParams* p) {
  PerceptionParams& c = p->perception;
  if (auto n = root.OptionalChild("perception")) {
    for (auto [key, field] : std::vector<std::pair<const char*, int*>>{
             {"views_per_viewpoint", &c.views_per_viewpoint}, {"width", &c.width}, {"height", &c.height},
             {"reference_views", &c.reference_views}, {"hue_bins", &c.hue_bins},
             {"saturation_bins", &c.saturation_bins}, {"min_saturation", &c.min_saturation},
             {"min_value", &c.min_value}, {"backprojection_threshold", &c.backprojection_threshold},
             {"min_blob_px", &c.min_blob_px}, {"max_candidates", &c.max_candidates},
             {"min_inliers", &c.min_inliers}, {"executions", &c.executions}}) {
      PB_RETURN_IF_ERROR(n->Read(key, field));
    }
    for (auto [key, field] : std::vector<std::pair<const char*, double*>>{
             {"camera_height_m", &c.camera_height_m}, {"jitter_position_m", &c.jitter_position_m},
             {"jitter_yaw_deg", &c.jitter_yaw_deg}, {"jitter_pitch_deg", &c.jitter_pitch_deg},
             {"reference_distance_m", &c.reference_distance_m}, {"crop_margin", &c.crop_margin},
             {"ratio", &c.ratio}, {"ransac_px", &c.ransac_px}}) {
      PB_RETURN_IF_ERROR(n->Read(key, field));
    }
    if (Status valid = c.Validate(); !valid.ok()) return n->Error(valid.message());
  }
  search_worlds::SearchBuildingParams& b = p->building;
  if (auto n = root.OptionalChild("building")) {
    PB_RETURN_IF_ERROR(n->Read("categories", &b.categories));
    for (auto [key, field] : std::vector<std::pair<const char*, double*>>{{"stand_height_m", &b.stand_height_m},
                                                                         {"stand_side_m", &b.stand_side_m},
                                                                         {"wall_height_m", &b.wall_height_m}}) {
      PB_RETURN_IF_ERROR(n->Read(key, field));
    }
    if (Status valid = b.Validate(); !valid.ok()) return n->Error(valid.message());
    for (const auto& category : b.categories) {
      const auto known = textures::TexturableCategories();
      if (std::find(known.begin(), known.end(), category) == known.end()) {
        return n->Child("categories").value().Error("'" + category + "' is not a textured product (box, can, bottle)");
      }
    }
  }
  if (p->mode != SearchMode::kPerception) {
    for (const char* key : {"perception", "building"}) {
      if (root.OptionalChild(key)) return root.Child(key).value().Error("only mode perception reads this key");
    }
  }
  return Status::Ok();
}

}  // namespace

Status ReadSearchParams(const ExperimentSpec& spec, const Registries& registries, SearchFamilyParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadMode(root, p));
  PB_RETURN_IF_ERROR(ReadWorld(root, p));
  PB_RETURN_IF_ERROR(ReadSizes(root, p));
  PB_RETURN_IF_ERROR(ReadPerception(root, p));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.search_planners, *m, item);
                      }));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p09
