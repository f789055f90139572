// Task family "odometry" (visual / depth odometry and mapping, p05; the sanity experiment's GICP
// baseline): frames of one sequence in order -> a camera pose per frame and a map.
//
// Stateful over a sequence (DESIGN.md "State over a sequence is per trial"): one instance per trial,
// fed Begin, then Step for every frame in order, then End. Instances share no state (no statics, no
// caches across instances), so trials on different threads or shards give identical results.
//
// Frames: T_world_camera maps camera-frame points (x right, y down, z forward, metres) to the world;
// the world is the first camera frame unless OdometrySetup says otherwise.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/sequence.h"
#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// What Begin gets.
struct OdometrySetup {
  /// The pose given to the first frame: identity makes the world the first camera frame; a family
  /// that compares against ground truth in the building frame may pass the true first pose.
  Pose T_world_first_camera = Pose::Identity();
  /// Seed of the method's random draws, if it has any: StreamSeed(experiment seed, trial id, "odometry_method").
  uint64_t seed = 0;
};

/// A map as a plain value (no PCL in this header): points in the world frame, with colours when the
/// method keeps them (`colors` empty or one per point).
struct PointMap {
  std::vector<Eigen::Vector3f> points;         // world, metres
  std::vector<std::array<uint8_t, 3>> colors;  // RGB, empty or points.size()
  bool empty() const { return points.empty(); }
};

/// What Step returns for one frame.
struct OdometryStepResult {
  size_t index = 0;          // SequenceFrame::index
  double timestamp_s = 0.0;  // SequenceFrame::timestamp_s
  /// The estimate for this frame. On a failed step (status not ok) the method's prediction (the last
  /// pose, or a motion model's guess), and the frame does not enter the method's state.
  Pose T_world_camera = Pose::Identity();
  Status status;
  StageTimes times;  // e.g. "cloud", "downsample", "registration"
  /// Method-specific per-frame numbers, e.g. {"iterations", 12}, {"fitness_m2", 1e-4}; stable
  /// snake_case keys (they may become CSV columns).
  std::vector<std::pair<std::string, double>> diagnostics;
};

/// What End returns.
struct OdometryResult {
  /// T_world_camera of every successful step, in step order (timestamps from the frames), so a
  /// trajectory evaluator associates it with the ground truth by timestamp.
  Trajectory trajectory;
  PointMap map;  // empty when the method builds none (or was asked not to)
  Status status; // not ok when no step succeeded
  StageTimes times;  // summed over the steps, plus the map stages
};

/// An odometry / mapping method. Made by its registered factory from JSON params (method_registry.h).
/// Not thread-safe: one trial's thread calls it. Call order: Begin, Step* (frames in increasing index),
/// End; Begin again starts a new sequence from scratch.
class OdometryEstimator {
 public:
  virtual ~OdometryEstimator() = default;
  /// The registered, stable snake_case name (e.g. "pcl_gicp_odometry").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Resets all state and starts a sequence. Errors: a setup the method cannot use (named).
  virtual Status Begin(const OdometrySetup& setup) = 0;
  /// Consumes the next frame. Never throws or crashes on bad input: an empty depth image, intrinsics
  /// that do not match the image, too few valid pixels, or a call before Begin give a non-ok status.
  virtual OdometryStepResult Step(const SequenceFrame& frame) = 0;
  /// Ends the sequence: the trajectory and the map. A call before Begin gives a non-ok status.
  virtual OdometryResult End() = 0;
};

}  // namespace perceptbench
