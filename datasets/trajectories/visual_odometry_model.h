// Simulated visual odometry (p10, Fallon and Leonard 2012, Sec. III-B): the labelled substitute for
// FOVIS, which is not in Debian. Every step's true planar relative motion (forward, lateral, yaw in
// the previous base frame) gets zero-mean Gaussian velocity noise sized to FOVIS's quoted mean
// velocity error (0.08 m/s indoors), and inside an outage interval the odometer reports no motion
// and raises the outage flag (the paper's "low levels of feature matching").
//
// Planar: poses are (x, y, theta) in the world's xy plane (metres, radians, theta about +z).
#pragma once

#include <cstdint>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench {

/// One interval without visual odometry: frames with start_s <= t < end_s (seconds of the sequence).
struct VoOutage {
  double start_s = 0.0;
  double end_s = 0.0;
  template <class F>
  void VisitFields(F&& f) {
    f("start_s", start_s);
    f("end_s", end_s);
  }
};

struct VisualOdometryNoiseParams {
  /// Mean magnitude of the planar velocity error, m/s: FOVIS's 0.08 m/s (paper Sec. III-B). Drawn as
  /// an isotropic 2D Gaussian per step whose per-axis sigma is mean / sqrt(pi / 2) (the mean of a
  /// Rayleigh magnitude is sigma sqrt(pi / 2)).
  double mean_velocity_error_mps = 0.08;
  /// Sigma of the yaw-rate error, rad/s. The paper gives none: 0.08 m/s is ~13 % of a ~0.6 m/s
  /// walking speed, and the same fraction of a ~0.3 rad/s turn rate gives 0.04 rad/s.
  double yaw_rate_sigma_radps = 0.04;
  /// Intervals with no visual odometry (seconds of the sequence), disjoint or not.
  std::vector<VoOutage> outages;

  /// Ok, or InvalidInput naming the field (a negative sigma, an outage with end_s < start_s).
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("mean_velocity_error_mps", mean_velocity_error_mps);
    f("yaw_rate_sigma_radps", yaw_rate_sigma_radps);
    f("outages", outages);
  }
};

/// What the simulated odometer reports along a base trajectory (T_world_base, x forward, z up).
struct VisualOdometryReadings {
  /// T_world_base as integrated by the odometer, index-aligned with the input: exact at frame 0, then
  /// each noisy relative motion composed onto the previous reading; z = the first pose's z, level.
  Trajectory poses;
  /// outage[k]: frame k is inside an outage (poses[k] == poses[k - 1]).
  std::vector<bool> outage;
};

/// REQUIRES: params.Validate().ok() (checked). Draws come from Rng(stream_seed), e.g.
/// StreamSeed(experiment seed, trial id, "visual_odometry"); a noise-free params set
/// (both sigmas 0) reproduces the truth's planar motion outside the outages.
VisualOdometryReadings SimulateVisualOdometry(const Trajectory& T_world_base, const VisualOdometryNoiseParams& params,
                                              uint64_t stream_seed);

}  // namespace perceptbench
