// The "p05_normals" family's experiment keys (p05_normals.h lists them).
#include <set>

#include "experiments/families/p05_manhattan/p05_normals_family.h"
#include "experiments/families/params_block.h"

namespace perceptbench::experiments::p05fam {
namespace {

Status ReadMethod(const ConfigNode& item, NormalMethodSpec* m) {
  PB_RETURN_IF_ERROR(item.Read("name", &m->name));
  std::string kind;
  PB_RETURN_IF_ERROR(item.Read("kind", &kind));
  auto params = item.OptionalChild("params");
  if (kind == "integral") {
    m->kind = NormalKind::kIntegral;
    return UpdateParamsBlock(params, &m->integral);
  }
  if (kind == "kdtree") {
    m->kind = NormalKind::kKdTree;
    return params ? params->Read("radius_m", &m->radius_m, 0.005, 2.0) : Status::Ok();
  }
  if (kind == "fals") {
    m->kind = NormalKind::kFals;
    if (!params) return Status::Ok();
    PB_RETURN_IF_ERROR(params->Read("window_px", &m->window_px, 1, 7));
    if (m->window_px % 2 == 0) return params->Child("window_px").value().Error("window_px must be 1, 3, 5 or 7");
    return Status::Ok();
  }
  return item.Error("kind: expected integral, kdtree or fals, got '" + kind + "'");
}

Status ReadMethods(const ConfigNode& root, P05NormalsParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode list, root.Child("normal_methods"));
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, list.Elements());
  if (items.empty()) return list.Error("list at least one normal method");
  std::set<std::string> names;
  for (const ConfigNode& item : items) {
    NormalMethodSpec m;
    PB_RETURN_IF_ERROR(ReadMethod(item, &m));
    if (m.name.empty()) return item.Error("name: a method needs a name");
    if (!names.insert(m.name).second) return item.Child("name").value().Error("duplicate method '" + m.name + "'");
    p->methods.push_back(std::move(m));
  }
  return Status::Ok();
}

}  // namespace

Status ReadP05NormalsParams(const ExperimentSpec& spec, P05NormalsParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(odometry::ReadSequences(root, spec.seed, &p->sequences));
  PB_RETURN_IF_ERROR(ReadP05Sensor(root, &p->sensor));
  PB_RETURN_IF_ERROR(ReadMethods(root, p));
  if (auto classes = root.OptionalChild("classes")) {
    PB_RETURN_IF_ERROR(classes->Read("planar_radius_px", &p->classes.planar_radius_px, 1, 50));
    PB_RETURN_IF_ERROR(classes->Read("planar_angle_deg", &p->classes.planar_angle_deg, 0.01, 30.0));
    PB_RETURN_IF_ERROR(classes->Read("border_px", &p->classes.border_px, 0, 100));
  }
  PB_RETURN_IF_ERROR(root.Read("within_deg", &p->within_deg, 0.01, 90.0));
  return root.Read("label_deg", &p->label_deg, 0.01, 45.0);
}

}  // namespace perceptbench::experiments::p05fam
