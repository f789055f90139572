// Shared test data for the method conformance suites: views of clearly different procedural CAD
// models rendered with the real OSMesa renderer (rendered once per process, then shared).
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/api/pose_estimator.h"
#include "methods/api/sample.h"
#include "renderers/camera.h"

namespace perceptbench::testing {

/// One rendered view: the sample (label = category), which model it shows and where.
struct ConformanceView {
  LabeledSample labeled;
  std::string model_id;
  Pose T_cam_obj = Pose::Identity();  // model frame -> camera frame
};

struct ConformanceData {
  std::vector<CadModel> models;           // ball_00, torus_00, bowl_00, mug_00
  std::vector<std::string> labels;        // their categories, in the same order
  std::vector<ConformanceView> training;  // icosahedron-vertex views (L = 1: 42 per model)
  std::vector<ConformanceView> held_out;  // 3 icosahedron-face-centre views (L = 0) per model, between
                                          // training views (about 20 degrees from the nearest one)

  std::vector<LabeledSample> TrainingSamples() const;
  PoseTrainingSet PoseTraining() const;
};

/// Ball, torus, bowl and mug (variant 0, seed 1) seen from 0.8 m by a 320 x 240 Kinect-like camera,
/// noise-free, colour on; clouds organized in the camera frame with NaN where nothing was hit.
/// Rendered on first use (about a second of CPU); an error when OSMesa is unavailable.
const Result<ConformanceData>& ConformanceViews();

}  // namespace perceptbench::testing
