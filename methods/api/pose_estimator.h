// Task family "recognition with 6-DOF pose": which models are in a scene and where
// (p01 CVFH + CRH, its VFH baseline, OUR-CVFH / ESF head-to-head rows).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// A rendered (or recorded) training view of one model with its ground-truth pose.
struct TrainingView {
  std::string model_id;  // CadModel::id of the object in the view
  Sample view;           // the view; cloud in the camera frame (x right, y down, z forward, metres)
  Pose T_cam_obj = Pose::Identity();  // model frame -> camera frame of this view
};

/// What a pose estimator trains on: the model database and, for view-based methods, rendered views.
/// The caller renders the views (renderers/views/view_sampling.h, e.g. p01's 42 icosahedron
/// vertices), so methods never own a GL context. Models share their meshes (immutable).
struct PoseTrainingSet {
  std::vector<CadModel> models;     // unique ids; meshes for ICP / verification, symmetries, metadata
  std::vector<TrainingView> views;  // every view's model_id is in `models`; may be empty for a method
                                    // that works from the meshes alone
};

/// One recognised object instance.
struct Hypothesis {
  std::string model_id;               // CadModel::id
  Pose T_cam_obj = Pose::Identity();  // model frame -> sensor (camera) frame of the sample
  /// Higher is better; comparable only within one method (p01: ICP inliers at 2 x voxel size).
  double score = 0.0;
  /// Index of the scene segment (cluster) this hypothesis explains, -1 when the method does not
  /// segment. Several hypotheses per segment are the ranked candidates (p01's N = 5 / 10 best).
  int segment = -1;
  /// Method-specific extras as strings, e.g. p01's {"stable_pose": "2", "hidden_affordances":
  /// "containment"}. Keys are stable snake_case (they may become CSV columns).
  std::map<std::string, std::string> attributes;
};

/// What Recognize returns. On failure `status` is not ok and `hypotheses` is empty.
struct RecognitionResult {
  /// Best first within each segment; segments in ascending order (deterministic).
  std::vector<Hypothesis> hypotheses;
  Status status;
  StageTimes times;  // e.g. segmentation, normals, descriptor, search, crh, icp (summed over segments)
};

/// A recogniser with 6-DOF pose. Made by its registered factory from JSON params (method_registry.h).
///
/// Thread safety: as ObjectClassifier (Train exclusive; Recognize const and concurrent-safe after).
class PoseEstimator {
 public:
  virtual ~PoseEstimator() = default;
  /// The registered, stable snake_case name (e.g. "p01_cvfh_crh").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Learns the model set (replacing any previous training). Errors name the model or view id; on
  /// error the previous state is kept.
  virtual Status Train(const PoseTrainingSet& training) = 0;
  /// Recognises the objects in one observation (a scene, or one segmented object). Never throws or
  /// crashes on bad input; an empty / all-NaN / too small cloud or an untrained method gives a
  /// non-ok status.
  virtual RecognitionResult Recognize(const Sample& sample) const = 0;
};

}  // namespace perceptbench
