// Every built-in method, registered explicitly by stable snake_case name (DESIGN.md "Registration
// is explicit"). Names appear verbatim in experiment files and CSV columns: never rename one.
#pragma once

#include "methods/api/method_registry.h"
#include "methods/api/object_classifier.h"
#include "methods/api/pose_estimator.h"
#include "methods/api/surface_reconstructor.h"

namespace perceptbench {

/// One registry per task family. Family names (used in messages): "classification", "recognition",
/// "surface_reconstruction".
struct Registries {
  MethodRegistry<ObjectClassifier> classifiers{"classification"};
  MethodRegistry<PoseEstimator> pose_estimators{"recognition"};
  MethodRegistry<SurfaceReconstructor> surface_reconstructors{"surface_reconstruction"};
};

/// Adds every built-in method to `registries`. Call once per Registries object (adding a name twice
/// is a programmer error).
void RegisterBuiltinMethods(Registries& registries);

}  // namespace perceptbench
