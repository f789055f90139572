// The "p04_clusters" family's params (p04_clusters_params.h).
#include "experiments/families/p04_edgelets/p04_clusters_params.h"

#include <algorithm>
#include <string>

#include "experiments/families/params_block.h"
#include "methods/p04_edgelets/p04_edgelets.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p04 {

namespace edgelets = ::perceptbench::p04;

const char* ConditionName(Condition c) {
  return c == Condition::kIsolated ? "isolated" : c == Condition::kOccluded ? "occluded" : "touching";
}

namespace {

Status ReadConditions(const ConfigNode& node, std::vector<Condition>* out) {
  std::vector<std::string> names;
  PB_RETURN_IF_ERROR(node.Read("conditions", &names));
  if (names.empty()) return node.Child("conditions").value().Error("list at least one condition");
  out->clear();
  for (const std::string& n : names) {
    if (n == "isolated") out->push_back(Condition::kIsolated);
    else if (n == "occluded") out->push_back(Condition::kOccluded);
    else if (n == "touching") out->push_back(Condition::kTouching);
    else return node.Child("conditions").value().Error("unknown condition '" + n + "' (isolated, occluded, touching)");
  }
  return Status::Ok();
}

}  // namespace

Status ReadClusterParams(const ExperimentSpec& spec, const Registries& registries, ClusterParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadP04SceneKeys(root, &p->scene));
  if (auto c = root.OptionalChild("clusters")) {
    if (c->Has("conditions")) PB_RETURN_IF_ERROR(ReadConditions(*c, &p->conditions));
    PB_RETURN_IF_ERROR(c->Read("per_condition", &p->per_condition, 1, 100000));
    if (auto v = c->OptionalChild("occluded_visible")) {
      PB_ASSIGN_OR_RETURN(std::vector<double> range, v->AsDoubleList());
      if (range.size() != 2 || !(range[0] >= 0 && range[0] < range[1] && range[1] <= 1)) {
        return v->Error("expected [min, max] with 0 <= min < max <= 1");
      }
      p->occluded_visible_min = range[0], p->occluded_visible_max = range[1];
    }
    PB_RETURN_IF_ERROR(c->Read("touching_gap_m", &p->touching_gap_m, 0.0, 0.5));
    PB_RETURN_IF_ERROR(c->Read("touching_visible_min", &p->touching_visible_min, 0.0, 1.0));
    PB_RETURN_IF_ERROR(c->Read("attempts", &p->attempts, 1, 1000));
  }
  const bool needs_neighbour = std::any_of(p->conditions.begin(), p->conditions.end(),
                                           [](Condition c) { return c != Condition::kIsolated; });
  if (needs_neighbour && p->scene.distractors.empty()) {
    return root.Child("objects").value().Error("occluded and touching clusters need distractors (their neighbours)");
  }
  if (auto r = root.OptionalChild("depth_regions")) PB_RETURN_IF_ERROR(UpdateParamsBlock(r, &p->regions));
  if (auto e = root.OptionalChild("evaluation")) PB_RETURN_IF_ERROR(e->Read("iou_threshold", &p->iou_threshold, 0.01, 1.0));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  bool have_detector = false, have_vfh = false;
  PB_ASSIGN_OR_RETURN(std::vector<MethodSpec> specs, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        if (m->name == edgelets::EdgeletDetector::kName && !have_detector) {
                          have_detector = true;
                          return CheckCreatable(registries.detectors_2d, *m, item);
                        }
                        if (registries.classifiers.Has(m->name) && !have_vfh) {
                          have_vfh = true;
                          return CheckCreatable(registries.classifiers, *m, item);
                        }
                        return item.Error("expected one p04_edgelets detector and one classifier (pcl_vfh_nn)");
                      }));
  if (!have_detector || !have_vfh) return methods.Error("list one p04_edgelets detector and one classifier");
  for (const MethodSpec& m : specs) (m.name == edgelets::EdgeletDetector::kName ? p->detector : p->vfh) = m;
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p04
