// pcl_vfh_nn_pose: a 6-DOF baseline in the manner of PCL's VFH tutorial ("Cluster Recognition and
// 6DOF Pose Estimation using VFH descriptors"): the VFH of the observed cluster is matched to every
// training view (pcl_vfh_nn's descriptor and metric); each of the closest views gives a hypothesis
// whose rotation is that view's object rotation and whose translation puts the view's centroid on the
// observed centroid. No roll recovery (VFH is roll-invariant; training and test views must share the
// camera "up" convention) and no ICP refinement — paper p01's full VFH baseline (CRH + ICP) is its
// own method.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "datasets/core/status.h"
#include "methods/api/pose_estimator.h"
#include "methods/baselines/vfh_nn/vfh_nn.h"

namespace perceptbench {

struct VfhNnPoseParams {
  /// Descriptor and histogram metric, as pcl_vfh_nn (nested keys "vfh.voxel_leaf_m", ...).
  VfhNnParams vfh;
  /// Hypotheses returned per sample: the closest training views, best first (p01 keeps the best
  /// N = 5 or 10 candidates; 5 here). In [1, 1000].
  int max_hypotheses = 5;

  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("vfh", vfh);
    f("max_hypotheses", max_hypotheses);
  }
};

class VfhNnPoseEstimator final : public PoseEstimator {
 public:
  static constexpr const char* kName = "pcl_vfh_nn_pose";

  static Result<std::unique_ptr<PoseEstimator>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit VfhNnPoseEstimator(const VfhNnPoseParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Needs views (the meshes are not used); model ids must be unique and every view's model known.
  Status Train(const PoseTrainingSet& training) override;
  /// Stages: ComputeVfh's plus "search" and "pose". Hypotheses: segment -1, score = -distance,
  /// attributes {"nearest_view": training view id, "distance": descriptor distance}.
  RecognitionResult Recognize(const Sample& sample) const override;

 private:
  struct Entry {
    std::string view_id;
    std::string model_id;
    std::vector<float> descriptor;
    Eigen::Matrix3d R_cam_obj;      // object rotation in the training view
    Eigen::Vector3d centroid_obj;   // the view's finite-point centroid in the model frame, metres
  };
  VfhNnPoseParams params_;
  std::vector<Entry> database_;
};

}  // namespace perceptbench
