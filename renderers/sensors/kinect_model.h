// Kinect v1 (structured light) depth noise, applied to a clean render after rendering (seeded).
//
// Model (each stage can be switched off through KinectNoiseParams):
//  1. dropouts from the clean geometry: range outside [min_range_m, max_range_m]; incidence angle
//     theta (between the surface normal and the camera ray) above max_incidence_deg; projector
//     shadow (the IR projector, offset along camera x by the baseline, cannot see the point).
//  2. lateral noise: the depth is resampled at (u, v) + N(0, sigma_L(theta)^2) px per axis,
//     sigma_L = 0.8 + 0.035 theta / (pi/2 - theta) px (Nguyen, Izadi, Lovell, 3DIMPVT 2012, Sec. 4).
//  3. axial noise: z += N(0, sigma_z(z, theta)^2),
//     sigma_z = 0.0012 + 0.0019 (z - 0.4)^2 + 0.0001 / sqrt(z) * theta^2 / (pi/2 - theta)^2 m
//     (Nguyen et al. 2012, Eq. 5; z in metres, theta in radians).
//  4. disparity quantisation: d = f b / z px rounded to 1/8 px (Kinect v1 sub-pixel refinement;
//     Khoshelham & Oude Elberink, Sensors 2012; ROS kinect_calibration), so the depth step at z is
//     z^2 / (8 f b). f = 580 px, b = 0.075 m.
// Registration (registered_to_rgb): by default the render is the IR (depth) camera's view and the RGB image
// shares its pixels, an ideal registration. With registered_to_rgb the render is the RGB camera's view, as
// the Kinect's registered mode (OpenNI depth registration) delivers depth: measured by the IR camera, which
// sits rgb_to_ir_offset_x_m along the RGB camera's x axis, and reprojected into the RGB camera's pixels.
// A pixel the IR camera cannot see (occluded from it) then has no depth, and the projector's shadow is cast
// from the projector's position in the RGB frame (rgb_to_ir_offset_x_m + projector_offset_x_m); both
// through ComputeProjectorShadow's visibility test. RGB, depth and mask stay pixel-aligned.
// Or, in the isotropic Gaussian mode, only: z += N(0, sigma^2) (paper p15, Kanezaki et al., used
// sigma = 0.5-5.0 mm on point coordinates; see AddIsotropicNoise for the 3D-point version).
//
// Frames: camera x right, y down, z forward, metres. Depth 0 = no return, in and out.
// Note: the Nguyen sigma_z is an empirical fit to real Kinect data, which already contains the
// quantisation; enabling both stages (the default, as in simkinect) slightly over-counts noise at
// long range. The reported statistics in the tests account for both.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "renderers/renderer.h"

namespace perceptbench {

struct KinectNoiseParams {
  enum class Mode {
    kNguyen2012,         // the structured-light model above (all stages)
    kIsotropicGaussian,  // only z += N(0, gaussian_sigma_mm^2); no dropouts, no quantisation
  };
  Mode mode = Mode::kNguyen2012;

  // --- dropouts ---
  bool range_cutoff = true;
  double min_range_m = 0.5;  // metres of eye-space z; Kinect v1 spec 0.5 (near mode 0.4) - 4.0 m (brief, issue 3)
  double max_range_m = 4.0;
  bool incidence_cutoff = true;
  double max_incidence_deg = 80.0;  // no return beyond ~80 degrees incidence (Nguyen 2012: data to ~80 deg)
  bool projector_shadow = true;
  double projector_offset_x_m = 0.075;  // projector position along camera +x, metres (Kinect v1: the IR
                                        // emitter sits on the sensor's right, so shadows fall to the left
                                        // of objects in the image). Sign sets the side.
  double shadow_depth_tolerance = 0.02;  // relative: a pixel is shadowed if its depth exceeds the projector
                                         // z-buffer by more than this fraction (not given; chosen to stay
                                         // above the z-buffer's interpolation error at 80 deg incidence)
  double tear_relative_jump = 0.05;  // relative depth jump between neighbouring pixels above which the
                                     // depth map is torn (not one surface): used for the projector z-buffer,
                                     // depth-gradient normals and bilinear resampling (5% ~ 87 deg at 525 px)

  // --- registration ---
  bool registered_to_rgb = false;  // the render is the RGB camera's view (see the file comment)
  double rgb_to_ir_offset_x_m = -0.025;  // IR camera position along the RGB camera's +x, metres: Kinect v1's
                                         // IR camera sits ~2.5 cm from the RGB camera, on the side away from
                                         // the projector (Smisek, Jancosek, Pajdla, ICCV-W 2011: 2.5 cm)
  // --- noise ---
  bool lateral_noise = true;  // sigma_L(theta) px, Nguyen 2012
  // sigma_L is in pixels of the Kinect's own 640x480 depth image; a render with another focal length
  // scales it by fx / lateral_reference_fx_px, so the jitter stays the same angle (a 160x120 render
  // would otherwise get 4x the lateral noise). 525 px = the default Kinect v1 intrinsics (camera.h).
  double lateral_reference_fx_px = 525.0;
  bool axial_noise = true;    // sigma_z(z, theta) m, Nguyen 2012
  double max_theta_for_noise_deg = 85.0;  // theta is clamped to this in sigma_z / sigma_L (their
                                          // theta / (pi/2 - theta) terms diverge at 90 deg); not in the paper

  // --- draws ---
  // The engine of every normal draw of the model. kMt19937_64: std::normal_distribution over the
  // harness's Rng (datasets/core/rng.h) and the reference stages, the default and what every
  // experiment file without this key gets. kXoshiroZiggurat: xoshiro256++ and the ziggurat
  // (renderers/sensors/fast_normal.h), the same distribution N(0, 1) with other draws, ~10x cheaper
  // per draw, and the fast stages (renderers/sensors/kinect_model_fast.h: the same model with
  // arithmetic that does not keep the reference's bits). kXoshiro128Lanes: 8 xoshiro128++ lanes and
  // the Box-Muller transform in float, and the lanes stages (renderers/sensors/kinect_model_simd.h: the
  // same model in vectorised float passes, one draw stream position per pixel); the engine of long
  // rendered sequences (renderers/sequences/rendered_sequence.h), where the model's cost per frame matters.
  enum class Generator { kMt19937_64, kXoshiroZiggurat, kXoshiro128Lanes };
  Generator generator = Generator::kMt19937_64;

  // --- quantisation ---
  bool quantize_disparity = true;
  double disparity_focal_px = 580.0;   // IR camera focal length used for disparity (ROS kinect_calibration)
  double baseline_m = 0.075;           // projector-camera baseline for disparity, metres
  double disparity_subpixel = 8.0;     // disparity is quantised to 1 / this pixel (Kinect v1: 1/8 px)

  // --- isotropic Gaussian mode ---
  double gaussian_sigma_mm = 1.0;  // millimetres; paper p15 sweeps 0.5 - 5.0 mm

  /// Ok, or a message naming the offending field.
  Status Validate() const;
  // The one field list of the params codec (datasets/core/params_codec.h): JSON keys = member names.
  template <class F>
  void VisitFields(F&& f) {
    f("mode", mode);
    f("range_cutoff", range_cutoff);
    f("min_range_m", min_range_m);
    f("max_range_m", max_range_m);
    f("incidence_cutoff", incidence_cutoff);
    f("max_incidence_deg", max_incidence_deg);
    f("projector_shadow", projector_shadow);
    f("projector_offset_x_m", projector_offset_x_m);
    f("shadow_depth_tolerance", shadow_depth_tolerance);
    f("tear_relative_jump", tear_relative_jump);
    f("registered_to_rgb", registered_to_rgb);
    f("rgb_to_ir_offset_x_m", rgb_to_ir_offset_x_m);
    f("lateral_noise", lateral_noise);
    f("lateral_reference_fx_px", lateral_reference_fx_px);
    f("axial_noise", axial_noise);
    f("max_theta_for_noise_deg", max_theta_for_noise_deg);
    f("quantize_disparity", quantize_disparity);
    f("disparity_focal_px", disparity_focal_px);
    f("baseline_m", baseline_m);
    f("disparity_subpixel", disparity_subpixel);
    f("gaussian_sigma_mm", gaussian_sigma_mm);
    f("generator", generator);
  }
};

/// The names of KinectNoiseParams::Mode in experiment files and JSON (params codec).
inline std::array<std::pair<KinectNoiseParams::Mode, const char*>, 2> EnumNames(KinectNoiseParams::Mode) {
  return {{{KinectNoiseParams::Mode::kNguyen2012, "nguyen2012"},
           {KinectNoiseParams::Mode::kIsotropicGaussian, "isotropic_gaussian"}}};
}

/// The names of KinectNoiseParams::Generator in experiment files and JSON (params codec).
inline std::array<std::pair<KinectNoiseParams::Generator, const char*>, 3> EnumNames(KinectNoiseParams::Generator) {
  return {{{KinectNoiseParams::Generator::kMt19937_64, "mt19937_64"},
           {KinectNoiseParams::Generator::kXoshiroZiggurat, "xoshiro256pp_ziggurat"},
           {KinectNoiseParams::Generator::kXoshiro128Lanes, "xoshiro128pp_lanes_box_muller"}}};
}

/// Axial sigma (metres) of the Nguyen 2012 model at depth z (m) and incidence theta (rad).
double KinectAxialSigma(double z_m, double theta_rad);
/// Lateral sigma (pixels) of the Nguyen 2012 model at incidence theta (rad).
double KinectLateralSigmaPx(double theta_rad);
/// Depth step (metres) of 1/subpixel disparity quantisation at depth z: z^2 / (subpixel f b).
double KinectQuantisationStep(double z_m, const KinectNoiseParams& params);

/// Incidence angle per pixel (radians; -1 where depth is 0 or no normal can be formed): from
/// view.normals when present (non-zero), else from central (or one-sided, at depth tears) depth
/// differences; `tear_relative_jump` as in KinectNoiseParams.
Image<float> ComputeIncidenceAngles(const RenderedView& view, double tear_relative_jump = 0.05);

/// Pixels (1 = shadowed) whose surface point the projector at (offset_x, 0, 0) in the camera frame
/// cannot see: shadow mapping with a per-row z-buffer built from the depth map seen from the
/// projector (same intrinsics, rows are epipolar lines since the offset is along x).
MaskImage ComputeProjectorShadow(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                                 const KinectNoiseParams& params);

/// Returns a copy of `clean` with Kinect noise applied to depth; mask and normals follow the depth
/// (cleared where the depth is dropped, resampled with the lateral jitter); rgb is copied.
/// Deterministic for (clean, params, seed); pass seed = StreamSeed(experiment, trial, "kinect_noise").
/// Errors: invalid params, empty depth, image sizes not matching the intrinsics.
Result<RenderedView> ApplyKinectNoise(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed);

/// Isotropic Gaussian noise on 3D points (each coordinate + N(0, sigma^2)), as paper p15 (Kanezaki
/// et al., Sec. IV-B) applied it to point coordinates. sigma in metres. Non-finite points stay as they are.
void AddIsotropicNoise(std::vector<Eigen::Vector3f>& points, double sigma_m, uint64_t seed);

}  // namespace perceptbench
