#include "experiments/families/classification.h"
#include "experiments/families/p03_lidar_templates/p03_lidar_family.h"
#include "experiments/families/render_check.h"
#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

void RegisterBuiltinFamilies(FamilyRegistry& registry) {
  registry.Add("classification",
               "object class from one view: CAD-trained methods, held-out instances, optional sensor noise",
               PlanClassification);
  registry.Add("p03_lidar_classification",
               "paper p03: 7-class LIDAR segments (HDL-64E street scans), field- or CAD-template-trained, 4-fold CV",
               PlanP03LidarClassification);
  registry.Add("render_check",
               "renderer sanity: GL depth vs analytic ray casting over the procedural CAD library, and throughput",
               PlanRenderCheck);
}

}  // namespace perceptbench::experiments
