// The "p07_shelf" family's experiment keys (p07_shelf.h lists them).
#include <algorithm>
#include <set>

#include "experiments/families/p07_odufinder/p07_shelf.h"
#include "experiments/families/params_block.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p07 {
namespace {

Status ReadShelf(const ConfigNode& root, ShelfParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode shelf, root.Child("shelf"));
  const int objects = static_cast<int>(p->catalogue.products.categories.size()) * p->catalogue.products.instances_per_category;
  PB_RETURN_IF_ERROR(shelf.Read("targets", &p->targets, 1, objects));
  PB_RETURN_IF_ERROR(shelf.Read("distance_min_m", &p->distance_min_m, 0.1, 10.0));
  PB_RETURN_IF_ERROR(shelf.Read("distance_max_m", &p->distance_max_m, 0.1, 10.0));
  if (p->distance_min_m > p->distance_max_m) return shelf.Error("distance_min_m is above distance_max_m");
  PB_RETURN_IF_ERROR(shelf.Read("yaw_max_deg", &p->yaw_max_deg, 0.0, 80.0));
  PB_RETURN_IF_ERROR(shelf.Read("elevation_max_deg", &p->elevation_max_deg, 0.0, 60.0));
  PB_RETURN_IF_ERROR(shelf.Read("gap_m", &p->gap_m, 0.0, 0.5));
  return shelf.Read("background_grey", &p->background_grey, 0.0, 1.0);
}

Status ReadConditions(const ConfigNode& root, ShelfParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode list, root.Child("conditions"));
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, list.Elements());
  if (items.empty()) return list.Error("list at least one condition");
  const int objects = static_cast<int>(p->catalogue.products.categories.size()) * p->catalogue.products.instances_per_category;
  std::set<std::string> names;
  for (const ConfigNode& item : items) {
    ShelfCondition c;
    PB_RETURN_IF_ERROR(item.Read("name", &c.name));
    if (c.name.empty() || !names.insert(c.name).second) return item.Error("each condition needs a distinct name");
    PB_RETURN_IF_ERROR(item.Read("neighbours", &c.neighbours, 0, std::min(8, objects - 1)));
    PB_RETURN_IF_ERROR(item.Read("occlusion", &c.occlusion, 0.0, 0.9));
    PB_RETURN_IF_ERROR(UpdateParamsBlock(item.OptionalChild("camera_effects"), &c.effects));
    PB_RETURN_IF_ERROR(item.Read("resolution_scale", &c.resolution_scale, 0.05, 1.0));
    p->conditions.push_back(std::move(c));
  }
  return Status::Ok();
}

Status ReadCompare(const ConfigNode& root, ShelfParams* p) {
  auto compare = root.OptionalChild("compare");
  if (!compare) return Status::Ok();
  PB_RETURN_IF_ERROR(compare->Read("fused", &p->fused_label));
  PB_RETURN_IF_ERROR(compare->Read("single", &p->single_label));
  for (const std::string* label : {&p->fused_label, &p->single_label}) {
    bool found = false;
    for (const DatabaseMethod& m : p->catalogue.methods) found = found || m.spec.label == *label;
    if (!found) return compare->Error("no method labelled '" + *label + "'");
  }
  PB_RETURN_IF_ERROR(compare->Read("family", &p->family_condition));
  if (p->family_condition.empty()) return Status::Ok();
  for (const ShelfCondition& c : p->conditions) {
    if (c.name == p->family_condition) return Status::Ok();
  }
  return compare->Child("family").value().Error("no condition named '" + p->family_condition + "'");
}

Status ReadBeyond(const ConfigNode& root, ShelfParams* p) {
  PB_RETURN_IF_ERROR(root.Read("cluster_purity", &p->cluster_purity));
  auto bins = root.OptionalChild("visible_fraction_bins");
  if (!bins) return Status::Ok();
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, bins->Elements());
  if (items.empty()) return bins->Error("list at least one bin");
  for (const ConfigNode& item : items) {
    PB_ASSIGN_OR_RETURN(std::vector<double> pair, item.AsDoubleList());
    if (pair.size() != 2 || !(pair[0] >= 0 && pair[0] < pair[1] && pair[1] <= 1)) {
      return item.Error("expected [low, high] with 0 <= low < high <= 1");
    }
    if (!p->visible_bins.empty() && pair[0] < p->visible_bins.back().second) {
      return item.Error("bins must be ascending and must not overlap");
    }
    p->visible_bins.emplace_back(pair[0], pair[1]);
  }
  return Status::Ok();
}

}  // namespace

Status ReadShelfParams(const ExperimentSpec& spec, const Registries& registries, ShelfParams* p) {
  const ConfigNode& root = spec.root;
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  PB_ASSIGN_OR_RETURN(ConfigNode catalogue, root.Child("catalogue"));
  p->catalogue.name = "catalogue";
  if (catalogue.Has("photos")) {
    return catalogue.Child("photos").value().Error("the shelf test renders its catalogue's products on the shelf, so it "
                                                   "needs products, not photos (photos work in p07_database files)");
  }
  PB_RETURN_IF_ERROR(ReadDatabaseImages(catalogue, spec.seed, &p->catalogue));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_RETURN_IF_ERROR(ReadOduMethods(methods, registries, &p->catalogue));
  PB_RETURN_IF_ERROR(ReadShelf(root, p));
  PB_RETURN_IF_ERROR(ReadConditions(root, p));
  PB_RETURN_IF_ERROR(ReadBeyond(root, p));
  return ReadCompare(root, p);
}

}  // namespace perceptbench::experiments::p07
