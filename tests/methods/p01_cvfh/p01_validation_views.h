// The validation views that p01's unstated settings are chosen on (issue 19 point 1): rendered views
// of the Table I model set that are not the test scenes. Test scenes are table-top compositions drawn
// from (experiment seed, "scene#k" trial ids) by datasets/scenes/tabletop; these are single objects
// seen alone from random directions, drawn from their own seed namespace (kP01ValidationSeed, trial
// ids "p01_validation/<model>/<k>"), so no view here is a test view and no test number chooses a
// setting.
//
// Models: cylinder, ball, book, open_box, mug, bowl (procedural variant 0, as experiments/p01_cvfh/
// table1.yaml). Training: the 42 icosahedron-vertex views at 1 m, noise-free, 640 x 480 Kinect v1
// intrinsics (the experiment's training set). Validation: per model `views_per_model` cameras at a
// uniform distance in [0.7, 1.2] m (the table-top cameras' range), a uniform direction on the sphere
// and a uniform roll, rendered with the renderer's camera-frame normals and passed through the Kinect
// v1 noise model (renderers/sensors/kinect_model.h, default params).
#pragma once

#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/rendered_view.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/api/pose_estimator.h"
#include "methods/api/sample.h"

namespace perceptbench::testing {

/// The validation seed namespace (any fixed value other than the experiments' seeds 1 and 2).
inline constexpr uint64_t kP01ValidationSeed = 19019;

struct P01ValidationView {
  std::string model_id;
  Pose T_cam_obj = Pose::Identity();
  RenderedView clean;  // noise-free depth and the renderer's true camera-frame normals
  Sample sample;       // the noisy view's finite points (the object alone), camera frame, metres
};

struct P01ValidationSet {
  std::vector<CadModel> models;
  PoseTrainingSet training;  // 42 noise-free views per model
  std::vector<P01ValidationView> views;  // views_per_model per model, model-major
};

/// The set above with `views_per_model` validation views per model, rendered on first use and kept
/// per process (one per distinct count). An error when OSMesa is unavailable.
const Result<P01ValidationSet>& P01ValidationViews(int views_per_model);

}  // namespace perceptbench::testing
