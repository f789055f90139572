#include "methods/register_builtin.h"

#include "methods/baselines/greedy_projection/greedy_projection.h"
#include "methods/baselines/vfh_nn/vfh_nn.h"
#include "methods/baselines/vfh_nn/vfh_nn_pose.h"

namespace perceptbench {

void RegisterBuiltinMethods(Registries& registries) {
  // ---- classification ----
  registries.classifiers.Add(VfhNnClassifier::kName,
                             "baseline: PCL VFH (308 bins, Rusu 2010) of the view + nearest training view (L1 or "
                             "chi-square)",
                             &VfhNnClassifier::Create);

  // ---- recognition with 6-DOF pose ----
  registries.pose_estimators.Add(VfhNnPoseEstimator::kName,
                                 "baseline: VFH nearest training views (PCL VFH tutorial); rotation of the view, "
                                 "translation from centroids; no roll recovery, no ICP",
                                 &VfhNnPoseEstimator::Create);

  // ---- surface reconstruction ----
  registries.surface_reconstructors.Add(GreedyProjectionReconstructor::kName,
                                        "baseline: PCL greedy projection triangulation (Marton 2009) after voxel "
                                        "grid + normals",
                                        &GreedyProjectionReconstructor::Create);
}

}  // namespace perceptbench
