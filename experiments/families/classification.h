// Task family "classification": object class recognition from single rendered views with any
// registered ObjectClassifier (methods/api/object_classifier.h). CAD-trained protocol: training
// views are noise-free renders of the training instances; test views are renders of held-out
// instances of the same categories, optionally with a sensor noise model.
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanClassification(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
