// Shared test data for the method conformance suites: views of clearly different procedural CAD
// models rendered with the real OSMesa renderer (rendered once per process, then shared).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/api/pose_estimator.h"
#include "methods/api/sample.h"
#include "methods/register_builtin.h"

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

/// The built-in method registries (RegisterBuiltinMethods), made once per process.
const Registries& BuiltinRegistries();

/// A sample with id `id` holding `cloud`.
Sample CloudSample(const std::string& id, pcl::PointCloud<pcl::PointXYZRGB> cloud);

/// A usable cloud without rendering: the camera-facing half of a 4 cm sphere at 0.8 m, 2 mm grid.
Sample SphereCapSample();

/// Clouds no method can use; each must give a failed status, never a crash or a result: null, empty,
/// organized all-NaN (is_dense claiming true; index 2), infinite only, a single point, one point
/// repeated 200 times (no surface).
std::vector<Sample> UnusableSamples();

}  // namespace perceptbench::testing
