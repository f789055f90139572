#include "experiments/families/classification.h"
#include "experiments/families/render_check.h"
#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

void RegisterBuiltinFamilies(FamilyRegistry& registry) {
  registry.Add("classification",
               "object class from one view: CAD-trained methods, held-out instances, optional sensor noise",
               PlanClassification);
  registry.Add("render_check",
               "renderer sanity: GL depth vs analytic ray casting over the procedural CAD library, and throughput",
               PlanRenderCheck);
}

}  // namespace perceptbench::experiments
