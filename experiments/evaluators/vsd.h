// VSD, Visible Surface Discrepancy (Hodan, Michel et al., "BOP: Benchmark for 6D Object Pose Estimation",
// ECCV 2018; original "tlinear" cost: Hodan et al., "On Evaluation of 6D Object Pose Estimation", ECCVW 2016).
// Port of bop_toolkit_lib/pose_error.py vsd with visibility.py in mode "bop19".
//
// Rendering is the caller's job (the evaluator module does not depend on a renderer): pass the depth of
// the model rendered alone at the estimated and at the GT pose, with the same intrinsics as the test depth.
// All depths are metres along the camera z axis (0 = no measurement / no surface), camera frame x right,
// y down, z forward; BOP's millimetre tolerances become metres here (delta 15 mm -> 0.015).
#pragma once

#include <vector>

#include "datasets/core/camera.h"      // CameraIntrinsics (header-only use)
#include "datasets/core/image.h"   // DepthImage
#include "datasets/core/status.h"

namespace perceptbench::evaluators {

/// Pixel-wise matching cost of VSD.
enum class VsdCost {
  kStep,             // c = [ |D_est - D_gt| >= tau ]   (BOP, SIXD 2017 onwards; bop "step")
  kTruncatedLinear,  // c = min(1, |D_est - D_gt| / tau) (ECCVW'16; bop "tlinear")
};

struct VsdParams {
  /// Visibility tolerance delta, metres. BOP19: 15 mm (ITODD 5 mm), eval_bop19_pose.py "vsd_deltas".
  double delta_m = 0.015;
  /// Misalignment tolerances tau: fractions of the diameter when `normalized_by_diameter`, else metres.
  /// Default: BOP19 np.arange(0.05, 0.51, 0.05) (see BopVsdTaus()).
  std::vector<double> taus;
  /// BOP19: True (vsd_normalized_by_diameter).
  bool normalized_by_diameter = true;
  VsdCost cost = VsdCost::kStep;

  VsdParams();
  /// Names the bad field: delta_m must be finite and >= 0; taus non-empty, finite, > 0.
  Status Validate() const;
};

/// Depth image -> distance image: each pixel's Euclidean distance from the camera centre to its 3D point,
/// sqrt(((u - cx) d / fx)^2 + ((v - cy) d / fy)^2 + d^2), 0 where depth is 0 (bop misc.depth_im_to_dist_im).
Image<double> DepthToDistance(const DepthImage& depth, const CameraIntrinsics& K);

/// VSD errors, one per params.taus entry, each in [0, 1]:
///   e = ( sum_{p in V_gt and V_est} c(p) + |V_gt or V_est| - |V_gt and V_est| ) / |V_gt or V_est|,
/// with distance images D and visibility masks (bop19 mode: a model pixel is visible when
/// D_model - D_test <= delta or the test depth is missing, and D_model > 0); V_est also includes the pixels
/// of V_gt where the estimate has a surface (ECCVW'16 eq. 14). If the union is empty every error is 1.
/// `diameter_m` is used only when params.normalized_by_diameter (then it must be > 0).
/// Bad input (Status): invalid params, empty or multi-channel images, images of different sizes.
Result<std::vector<double>> Vsd(const DepthImage& depth_test, const DepthImage& depth_est,
                                const DepthImage& depth_gt, const CameraIntrinsics& K, double diameter_m,
                                const VsdParams& params = VsdParams());

}  // namespace perceptbench::evaluators
