// p05 Sec. III (Fig. 2c, Fig. 3a): depth holes filled only to smooth the normals of valid pixels, then
// PCL's integral-image normals (Holzer et al., the paper's [18]) on the organized depth cloud.
//
// The paper names neither the fill ([19]: "depth diffusion") nor any normal parameter; every one is a
// named field below with PCL's default, and fig3 sweeps them. The fill reaches only as far into a
// hole as the normal window of a valid pixel does (window_px / 2 pixels, Chebyshev): farther filled
// depth could not change a valid pixel's normal. Filled pixels never leave this module as points:
// the grid has NaN points and normals wherever the input depth had no return.
#pragma once

#include <array>
#include <utility>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "methods/api/manhattan_estimator.h"
#include "methods/api/stage_times.h"

namespace perceptbench::p05 {

/// Depth hole fill before the normals.
enum class HoleFill {
  kNone,       // holes stay holes (PCL's window then skips them)
  kDiffusion,  // each pass gives every hole pixel next to known depth the mean of its known 8-neighbours
  kInpaint,    // cv::inpaint (Telea 2004) on the depth in millimetres (16 bit); depths beyond 65 m saturate
};
inline std::array<std::pair<HoleFill, const char*>, 3> EnumNames(HoleFill) {
  return {{{HoleFill::kNone, "none"}, {HoleFill::kDiffusion, "diffusion"}, {HoleFill::kInpaint, "inpaint"}}};
}

/// pcl::IntegralImageNormalEstimation::NormalEstimationMethod.
enum class IntegralNormalMethod { kCovarianceMatrix, kAverage3dGradient, kAverageDepthChange, kSimple3dGradient };
inline std::array<std::pair<IntegralNormalMethod, const char*>, 4> EnumNames(IntegralNormalMethod) {
  return {{{IntegralNormalMethod::kCovarianceMatrix, "covariance_matrix"},
           {IntegralNormalMethod::kAverage3dGradient, "average_3d_gradient"},
           {IntegralNormalMethod::kAverageDepthChange, "average_depth_change"},
           {IntegralNormalMethod::kSimple3dGradient, "simple_3d_gradient"}}};
}

/// pcl::IntegralImageNormalEstimation::BorderPolicy (the paper's image-border margin, Fig. 3 text).
enum class NormalBorder { kIgnore, kMirror };
inline std::array<std::pair<NormalBorder, const char*>, 2> EnumNames(NormalBorder) {
  return {{{NormalBorder::kIgnore, "ignore"}, {NormalBorder::kMirror, "mirror"}}};
}

struct NormalParams {
  /// Not in the paper; PCL 1.13's defaults (its constructor) for all five.
  IntegralNormalMethod method = IntegralNormalMethod::kAverage3dGradient;
  double window_px = 10.0;                // setNormalSmoothingSize, pixels; > 0
  double max_depth_change_factor = 0.02;  // setMaxDepthChangeFactor (metres at 1 m); > 0
  bool depth_dependent_smoothing = false; // setDepthDependentSmoothing
  NormalBorder border = NormalBorder::kIgnore;
  /// The paper fills holes ([19], algorithm not given); diffusion is the closest reading of its
  /// "Depth Diffusion" (Fig. 2c).
  HoleFill hole_fill = HoleFill::kDiffusion;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("method", method);
    f("window_px", window_px);
    f("max_depth_change_factor", max_depth_change_factor);
    f("depth_dependent_smoothing", depth_dependent_smoothing);
    f("border", border);
    f("hole_fill", hole_fill);
  }
};

/// `depth` with its holes (0) filled by `fill` up to `reach_px` pixels (Chebyshev) from known depth;
/// holes farther away stay 0.
DepthImage FillDepthHoles(const DepthImage& depth, HoleFill fill, int reach_px);

/// The grid of a depth image's points (back-projected at intrinsics `k`; NaN where the depth has no
/// return) with every normal NaN: what each normal method fills.
OrientedGrid DepthPointGrid(const DepthImage& depth, const CameraIntrinsics& k);

/// The oriented grid of a depth image (metres along z, 0 = no return) at intrinsics `k`: points by
/// back-projection, normals from PCL's integral images on the filled depth, flipped towards the
/// camera; NaN point and normal where the input has no return or PCL gives no normal. `times` (may
/// be null) receives "hole_fill" and "normals". Errors: an empty depth image, or intrinsics of another
/// size (kInvalidInput); kInternal if PCL throws.
Result<OrientedGrid> EstimateIntegralNormals(const DepthImage& depth, const CameraIntrinsics& k,
                                             const NormalParams& params, StageTimes* times);

}  // namespace perceptbench::p05
