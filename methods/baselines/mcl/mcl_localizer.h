// mcl_likelihood_field: the localization baseline (issue 14). Monte Carlo localization (Thrun,
// Burgard and Fox, Probabilistic Robotics, Table 8.2) with a fixed particle count:
//  - motion: sample_motion_model_odometry (Table 5.6; datasets/trajectories/odometry_model.h) on the
//    frame's wheel odometry, every frame;
//  - measurement: likelihood_field_range_finder_model (Table 6.3) of the planar laser scan against the
//    occupancy grid's likelihood field, on max_beams evenly spaced beams (no-return beams skipped, as
//    the table's "if z != z_max"); weights in log space, normalised by the largest;
//  - resampling: low_variance_sampler (Table 4.4).
// Measurement and resampling run on the first frame and then whenever the odometry has moved by
// update_min_translation_m or turned by update_min_rotation_rad since the last one (ROS amcl's
// update_min_d / update_min_a), so a robot standing still does not collapse its particles onto one
// scan's noise. The estimate is the particles' weighted mean (circular for theta) and covariance.
//
// Needs LocalizationMap::grid; every frame needs `laser` and `odometry`. Draws come from
// Rng(LocalizationSetup::seed) only.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "datasets/trajectories/odometry_model.h"
#include "methods/api/localizer.h"

namespace perceptbench {

struct MclParams {
  /// Particles, fixed (no KLD adaptation): ROS amcl's max_particles (5000), enough to cover a floor
  /// of ~10 rooms at a global start.
  int particles = 5000;
  /// Beams used per scan, evenly spaced over the scan: amcl's laser_max_beams (30).
  int max_beams = 30;
  // Table 6.3's mixture; the book gives no values, these are amcl's laser_z_hit, laser_z_rand,
  // laser_sigma_hit and laser_likelihood_max_dist.
  double z_hit = 0.95;
  double z_random = 0.05;
  double sigma_hit_m = 0.2;
  double likelihood_max_distance_m = 2.0;
  /// Odometry noise of the motion model (Table 5.6's alpha1..4; defaults amcl's 0.2 each).
  OdometryNoiseParams motion;
  /// Measurement gate (amcl's update_min_d = 0.2 m, update_min_a = pi / 6).
  double update_min_translation_m = 0.2;
  double update_min_rotation_rad = 0.5235987755982988;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("particles", particles);
    f("max_beams", max_beams);
    f("z_hit", z_hit);
    f("z_random", z_random);
    f("sigma_hit_m", sigma_hit_m);
    f("likelihood_max_distance_m", likelihood_max_distance_m);
    f("motion", motion);
    f("update_min_translation_m", update_min_translation_m);
    f("update_min_rotation_rad", update_min_rotation_rad);
  }
};

class MclLocalizer final : public Localizer {
 public:
  static constexpr const char* kName = "mcl_likelihood_field";
  static Result<std::unique_ptr<Localizer>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit MclLocalizer(const MclParams& params);
  ~MclLocalizer() override;

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// A global belief spreads the particles uniformly over the grid's free cells (uniform theta); a
  /// Gaussian one draws them from N(mean, covariance).
  Status Begin(const LocalizationSetup& setup) override;
  /// Stages "motion", "measurement", "resample". Diagnostics: "updated" (1 when the measurement ran)
  /// and "effective_particles" (1 / sum w^2 of the normalised weights before resampling; the particle
  /// count when no measurement ran).
  LocalizationStepResult Step(const SequenceFrame& frame) override;
  LocalizationResult End() override;

 private:
  struct State;
  MclParams params_;
  std::unique_ptr<State> state_;  // null before Begin
};

}  // namespace perceptbench
