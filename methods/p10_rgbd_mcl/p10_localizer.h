// p10 (Fallon and Leonard 2012, "Robust 3D Monte Carlo Localization using an RGB-D Camera and a
// Semantic Building Model") behind the Localizer interface (methods/api/localizer.h):
//  - p10_mcl_planes: the particle filter over (x, y, yaw, rates) propagated with the frame's visual
//    odometry (Eqs. 3-7; Eq. 8 on SequenceFrame::odometry_outage), weighted by Eqs. 9-11 on a pixel
//    grid of the depth image against the planar map, residual resampling at ESS / N below 0.5;
//  - p10_vo_only: the same propagation with no measurement (visual odometry dead reckoning).
// Height, pitch and roll come from a floor-plane fit in the depth (Sec. III-A), or from the mount.
//
// Needs LocalizationMap::planes (the planar polygons as a mesh: worlds' planes-only model, or
// Algorithms 1 + 2's map through PolygonsToMesh) for p10_mcl_planes; every frame needs `odometry`
// (the visual odometer's integrated T_world_base) and a depth image. Draws come from
// Rng(LocalizationSetup::seed) only.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <memory>
#include <string>
#include <utility>

#include "datasets/core/status.h"
#include "methods/api/localizer.h"
#include "methods/p10_rgbd_mcl/likelihood.h"
#include "methods/p10_rgbd_mcl/particle_filter.h"

namespace perceptbench::p10 {

/// Where height, pitch and roll of the camera come from (Sec. III-A: "typically" the floor plane).
enum class AttitudeSource { kFloorFit, kMount };
inline std::array<std::pair<AttitudeSource, const char*>, 2> EnumNames(AttitudeSource) {
  return {{{AttitudeSource::kFloorFit, "floor_fit"}, {AttitudeSource::kMount, "mount"}}};
}
/// The reported pose: the particles' weighted mean, or the particle of largest weight (Fig. 4).
enum class EstimateKind { kWeightedMean, kBestParticle };
inline std::array<std::pair<EstimateKind, const char*>, 2> EnumNames(EstimateKind) {
  return {{{EstimateKind::kWeightedMean, "weighted_mean"}, {EstimateKind::kBestParticle, "best_particle"}}};
}

struct P10MclParams {
  int particles = 150;  // Sec. IV: 150 particles in every Table I run
  MotionParams motion;  // Eqs. 3-8
  LikelihoodParams likelihood;  // Eqs. 9-11
  double resample_ess_fraction = 0.5;  // Sec. III-C: residual resampling when ESS / N < 0.5
  // Sec. III-C: 160-200 points; a regular 16 x 12 pixel grid gives 192 (fewer where depth is missing).
  int grid_columns = 16;
  int grid_rows = 12;
  AttitudeSource attitude = AttitudeSource::kFloorFit;
  // Not in the paper: which submap a particle is weighed against. Literal Algorithm 2: the planes
  // within 5 m (polygon distance) of the filter's mean before the update; 0 takes the whole map.
  double submap_radius_m = 5.0;
  EstimateKind estimate = EstimateKind::kWeightedMean;
  double floor_z_m = 0.0;  // world height of the floor the robot is on (worlds: floor 0 at z = 0)
  // Floor fit (the paper gives no method): RANSAC for a plane within 15 degrees of level among the
  // points within 0.5 m of the mount's floor (head-bob 5 cm + 5 degrees at 5 m), every 8th pixel,
  // 3 cm inliers (Algorithm 1's threshold), at least 50 of them, else the mount is used.
  double floor_band_m = 0.5;
  double floor_max_tilt_deg = 15.0;
  int floor_pixel_stride = 8;
  int floor_min_inliers = 50;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("particles", particles);
    f("motion", motion);
    f("likelihood", likelihood);
    f("resample_ess_fraction", resample_ess_fraction);
    f("grid_columns", grid_columns);
    f("grid_rows", grid_rows);
    f("attitude", attitude);
    f("submap_radius_m", submap_radius_m);
    f("estimate", estimate);
    f("floor_z_m", floor_z_m);
    f("floor_band_m", floor_band_m);
    f("floor_max_tilt_deg", floor_max_tilt_deg);
    f("floor_pixel_stride", floor_pixel_stride);
    f("floor_min_inliers", floor_min_inliers);
  }
};

/// T_level_camera: camera frame -> the level frame on the floor below the base (x forward, z up,
/// floor at z = 0), from the mount T_base_camera, corrected by a floor fit when `params.attitude`
/// says so and a floor is found (*floor_found then true).
Pose LevelFromCamera(const DepthImage& depth, const CameraIntrinsics& k, const Pose& T_base_camera,
                     const P10MclParams& params, bool* floor_found);

class P10MclLocalizer final : public Localizer {
 public:
  enum class Variant { kPlanes, kVoOnly };
  static constexpr const char* kPlanesName = "p10_mcl_planes";
  static constexpr const char* kVoOnlyName = "p10_vo_only";
  static Result<std::unique_ptr<Localizer>> CreatePlanes(const nlohmann::json& params);
  static Result<std::unique_ptr<Localizer>> CreateVoOnly(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  P10MclLocalizer(const P10MclParams& params, Variant variant);
  ~P10MclLocalizer() override;

  std::string Name() const override;
  nlohmann::json ParamsJson() const override;
  /// Particles from the Gaussian belief (the paper assumes p(A_0) known: a global belief is an error),
  /// rates 0, weights 1 / N.
  Status Begin(const LocalizationSetup& setup) override;
  /// Stages "motion", "measurement", "resample". Diagnostics: "points" (grid points used), "planes"
  /// (in the submap), "effective_particles" (before resampling), "resampled", "vo_outage",
  /// "floor_found". A frame without valid depth is predicted only ("points" 0).
  LocalizationStepResult Step(const SequenceFrame& frame) override;
  LocalizationResult End() override;

 private:
  struct State;
  P10MclParams params_;
  Variant variant_;
  std::unique_ptr<State> state_;
};

}  // namespace perceptbench::p10
