#include "experiments/families/render_check.h"
#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

void RegisterBuiltinFamilies(FamilyRegistry& registry) {
  registry.Add("render_check",
               "renderer sanity: GL depth vs analytic ray casting over the procedural CAD library, and throughput",
               PlanRenderCheck);
}

}  // namespace perceptbench::experiments
