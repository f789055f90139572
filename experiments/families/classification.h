// Task family "classification": object class recognition from single rendered views with any
// registered ObjectClassifier (methods/api/object_classifier.h). CAD-trained protocol: training
// views are noise-free renders of the training instances; test views are renders of held-out
// instances of the same categories, optionally with a sensor noise model. Dataset kinds: `procedural`
// (seeded variants of the procedural CAD library) and `mesh_folder` (the user's meshes,
// datasets/mesh_folder/mesh_folder.h: categories from models.yaml, instances = the models of a category,
// ordered by id; the report's tables/dataset_models.csv lists the name -> id mapping and units warnings).
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanClassification(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
