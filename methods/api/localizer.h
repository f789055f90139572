// Task family "localization" (p10; the MCL baseline): a map of the building, an initial belief and
// the frames of a sequence with their odometry -> a planar pose with its covariance per frame.
//
// Stateful over a sequence (DESIGN.md "State over a sequence is per trial"): one instance per trial,
// fed Begin, then Step for every frame in order, then End. Instances share no state (no statics, no
// caches across instances; every random draw comes from LocalizationSetup::seed), so trials on
// different threads or shards give identical results.
//
// Pose: the robot base on one floor as (x, y, theta): world xy in metres, theta the heading of the
// base's +x axis about world +z in radians, wrapped to (-pi, pi] (datasets/trajectories/odometry_model.h).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/sequence.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/worlds/occupancy_grid.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// What the localizer is given of the building: the floor's occupancy grid and / or the planes-only
/// model (datasets/worlds/building_export.h: walls, floors, ceilings, no furniture), shared and
/// immutable. A method states which it needs; a map without it is an error of Begin.
struct LocalizationMap {
  int floor = 0;
  std::shared_ptr<const worlds::OccupancyGrid> grid;  // may be null
  std::shared_ptr<const Mesh> planes;                 // world frame, metres; may be null
};

/// A planar belief: a Gaussian over (x, y, theta), or no knowledge at all ("global" localization:
/// anywhere free on the map, any heading).
struct PoseBelief {
  bool global = false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();            // (x m, y m, theta rad)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of (x, y, theta): m^2, rad^2; symmetric PSD

  static PoseBelief Global() {
    PoseBelief b;
    b.global = true;
    return b;
  }
  static PoseBelief Gaussian(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance) {
    PoseBelief b;
    b.mean = mean;
    b.covariance = covariance;
    return b;
  }
};

/// What Begin gets.
struct LocalizationSetup {
  LocalizationMap map;
  PoseBelief initial;
  /// Seed of every random draw: StreamSeed(experiment seed, trial id, "localizer").
  uint64_t seed = 0;
};

/// What Step returns for one frame.
struct LocalizationStepResult {
  size_t index = 0;          // SequenceFrame::index
  double timestamp_s = 0.0;  // SequenceFrame::timestamp_s
  /// The estimate after this frame; on a failed step the belief before it (the frame is not used).
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();            // (x m, y m, theta rad) of the base
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of pose: m^2, rad^2
  Status status;
  StageTimes times;  // e.g. "motion", "measurement", "resample"
  /// Method-specific per-frame numbers, e.g. {"effective_particles", 812}; stable snake_case keys.
  std::vector<std::pair<std::string, double>> diagnostics;

  /// The pose as T_world_base on the floor plane at height `floor_z_m` (x forward, z up).
  Pose T_world_base(double floor_z_m = 0.0) const {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(pose.x(), pose.y(), floor_z_m);
    return T;
  }
};

/// What End returns.
struct LocalizationResult {
  Status status;     // not ok when no step succeeded or Begin was not called
  StageTimes times;  // summed over the steps
};

/// A localizer. Made by its registered factory from JSON params (method_registry.h). Not
/// thread-safe: one trial's thread calls it. Call order: Begin, Step* (frames in increasing index),
/// End; Begin again starts over.
class Localizer {
 public:
  virtual ~Localizer() = default;
  /// The registered, stable snake_case name (e.g. "mcl_likelihood_field").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Resets all state and takes the map and the initial belief. Errors: the map part the method needs
  /// is missing or unusable (no free cell), a belief with a non-finite mean or a covariance that is
  /// not symmetric positive semi-definite.
  virtual Status Begin(const LocalizationSetup& setup) = 0;
  /// Consumes the next frame (its odometry, laser scan and / or images as the method uses them). Never
  /// throws or crashes on bad input: a frame without the sensor the method needs (no laser, no
  /// odometry, an empty depth image) or a call before Begin gives a non-ok status.
  virtual LocalizationStepResult Step(const SequenceFrame& frame) = 0;
  virtual LocalizationResult End() = 0;
};

}  // namespace perceptbench
