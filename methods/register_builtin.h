// Every built-in method, registered explicitly by stable snake_case name (DESIGN.md "Registration
// is explicit"). Names appear verbatim in experiment files and CSV columns: never rename one.
#pragma once

#include "methods/api/active_searcher.h"
#include "methods/api/image_retriever.h"
#include "methods/api/local_features.h"
#include "methods/api/localizer.h"
#include "methods/api/method_registry.h"
#include "methods/api/object_detector_2d.h"
#include "methods/api/object_classifier.h"
#include "methods/api/odometry_estimator.h"
#include "methods/api/place_recognizer.h"
#include "methods/api/pose_estimator.h"
#include "methods/api/search_planner.h"
#include "methods/api/surface_reconstructor.h"

namespace perceptbench {

/// One registry per task family. Family names (used in messages): "classification", "recognition",
/// "surface_reconstruction", for images "local_features", "image_retrieval", "detection_2d", for
/// sequences (stateful, one instance per trial) "odometry", "localization", "place_recognition",
/// "active_search", and "search_planning" (p09).
struct Registries {
  MethodRegistry<ObjectClassifier> classifiers{"classification"};
  MethodRegistry<PoseEstimator> pose_estimators{"recognition"};
  MethodRegistry<SurfaceReconstructor> surface_reconstructors{"surface_reconstruction"};
  MethodRegistry<LocalFeatureDetector> local_features{"local_features"};
  MethodRegistry<ImageRetriever> image_retrievers{"image_retrieval"};
  MethodRegistry<ObjectDetector2d> detectors_2d{"detection_2d"};
  MethodRegistry<OdometryEstimator> odometry{"odometry"};
  MethodRegistry<Localizer> localizers{"localization"};
  MethodRegistry<PlaceRecognizer> place_recognizers{"place_recognition"};
  MethodRegistry<ActiveSearcher> searchers{"active_search"};
  MethodRegistry<SearchPlanner> search_planners{"search_planning"};
};

/// Adds every built-in method to `registries`. Call once per Registries object (adding a name twice
/// is a programmer error).
void RegisterBuiltinMethods(Registries& registries);

}  // namespace perceptbench
