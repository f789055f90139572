// pcl_gicp_odometry: the odometry baseline (issue 14). Frame-to-frame registration with PCL's
// GeneralizedIterativeClosestPoint (Segal, Haehnel, Thrun, "Generalized-ICP", RSS 2009) on
// voxel-downsampled depth clouds; the trajectory chains the frame-to-frame motions; the map is every
// registered frame's points in the world, averaged per map voxel.
//
// Per frame: depth pixels (every pixel_stride-th row and column) with depth in [min_depth_m,
// max_depth_m] -> camera-frame points -> pcl::VoxelGrid (centroid per voxel_leaf_m voxel) -> GICP of
// this cloud (source) onto the previous registered cloud (target) from the initial guess -> T_prev_cur;
// T_world_cur = T_world_prev * T_prev_cur. A frame whose registration does not converge keeps the
// predicted pose, is reported as a failed step and does not replace the target.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/odometry_estimator.h"

namespace perceptbench {

/// Where GICP starts from.
enum class OdometryGuess {
  kIdentity,          // no motion since the previous frame
  kConstantVelocity,  // the previous frame-to-frame motion again
};
/// Stable names: "identity", "constant_velocity".
inline std::vector<std::pair<OdometryGuess, const char*>> EnumNames(OdometryGuess) {
  return {{OdometryGuess::kIdentity, "identity"}, {OdometryGuess::kConstantVelocity, "constant_velocity"}};
}

struct GicpOdometryParams {
  // ---- cloud from depth ----
  /// Use every n-th pixel row and column; 1 = all (the voxel grid thins the cloud anyway).
  int pixel_stride = 1;
  /// Kinect v1's working range, metres: no depth below ~0.5 m (0.4 m kept for other sensors); beyond
  /// 4 m its noise (sigma ~ 2.85e-3 z^2, Khoshelham and Oude Elberink 2012) exceeds 4.5 cm.
  double min_depth_m = 0.4;
  double max_depth_m = 4.0;
  /// pcl::VoxelGrid leaf, metres. A choice (Segal 2009 registers raw scans): 5 cm leaves a few
  /// thousand points of a room-sized view, each with enough neighbours for GICP's covariances.
  double voxel_leaf_m = 0.05;
  /// Fewer points after downsampling fail the frame: GICP's covariances use correspondence_randomness
  /// neighbours, so a usable cloud needs several such patches (a choice: 50).
  int min_points = 50;
  // ---- pcl::GeneralizedIterativeClosestPoint (defaults are PCL 1.13's unless noted) ----
  /// Pairs farther apart are rejected, metres. Not PCL's 5 m placeholder: 4 x voxel_leaf_m covers
  /// inter-frame motions up to ~0.2 m (1 m/s at 5 Hz) and keeps far pairings out.
  double max_correspondence_m = 0.2;
  int max_iterations = 200;             // outer ICP iterations
  // PCL's GICP stops when an iteration changes every translation component by less than
  // transformation_epsilon (metres, not squared) and every rotation-matrix entry by less than
  // rotation_epsilon (pcl/registration/impl/gicp.hpp, computeTransformation's delta < 1).
  double transformation_epsilon = 5e-4; // 0.5 mm per iteration
  double rotation_epsilon = 2e-3;       // ~0.11 degrees per iteration
  int correspondence_randomness = 20;   // neighbours per point for the covariances (Segal 2009: 20)
  int max_optimizer_iterations = 20;    // BFGS iterations per outer iteration
  OdometryGuess initial_guess = OdometryGuess::kConstantVelocity;
  // ---- map ----
  bool build_map = true;
  /// Map voxel, metres: each map point is the mean of the registered points in one voxel (a choice:
  /// 5 cm, the registration's own resolution).
  double map_voxel_m = 0.05;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("pixel_stride", pixel_stride);
    f("min_depth_m", min_depth_m);
    f("max_depth_m", max_depth_m);
    f("voxel_leaf_m", voxel_leaf_m);
    f("min_points", min_points);
    f("max_correspondence_m", max_correspondence_m);
    f("max_iterations", max_iterations);
    f("transformation_epsilon", transformation_epsilon);
    f("rotation_epsilon", rotation_epsilon);
    f("correspondence_randomness", correspondence_randomness);
    f("max_optimizer_iterations", max_optimizer_iterations);
    f("initial_guess", initial_guess);
    f("build_map", build_map);
    f("map_voxel_m", map_voxel_m);
  }
};

class GicpOdometry final : public OdometryEstimator {
 public:
  static constexpr const char* kName = "pcl_gicp_odometry";
  static Result<std::unique_ptr<OdometryEstimator>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit GicpOdometry(const GicpOdometryParams& params);
  ~GicpOdometry() override;

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  Status Begin(const OdometrySetup& setup) override;
  /// Stages "cloud", "downsample", "registration", "map". Diagnostics: "points" (the downsampled
  /// cloud's size) and, after a registration, "fitness_m2" (PCL's getFitnessScore: mean squared
  /// distance of the registered points to their nearest target points within max_correspondence_m).
  OdometryStepResult Step(const SequenceFrame& frame) override;
  OdometryResult End() override;

 private:
  struct State;
  GicpOdometryParams params_;
  std::unique_ptr<State> state_;  // null before Begin
};

}  // namespace perceptbench
