// Task family "render_check" (sanity experiment, issue "Synthetic and real data"): renders every
// model of the procedural CAD library from a view sphere, compares the GL depth with the CPU ray
// caster's analytic ray distances, and measures render throughput including read-back and
// unprojection to an organized point cloud.
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanRenderCheck(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
