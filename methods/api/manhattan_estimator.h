// Task family "manhattan" (p05, Olufs and Vincze): one organized cloud with its normals -> the
// rotation of the scene's dominant Manhattan frame in the camera frame and a per-pixel axis label.
//
// Per frame and stateless: what a sequence carries over (the previous frame's rotation, which keeps the
// X/Y axes from swapping between frames) comes in as ManhattanPrior, so one instance serves any number
// of frames and threads in any order with identical results.
//
// Frames: camera x right, y down, z forward, metres. The Manhattan ("world") frame has Z along the
// floor normal (up); R_cam_world's columns are the world X, Y, Z axes in camera coordinates, so a
// world direction d_w is R_cam_world * d_w in the camera. A Manhattan frame is defined only up to the
// 24 proper symmetries of the cube; evaluators compare rotations modulo them
// (experiments/evaluators/manhattan_metrics.h).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/method_registry.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// An organized cloud with normals (no PCL in this header): pixel (u, v) is index v * width + u.
/// A pixel is valid when its point and its normal are finite; normals are unit length where valid.
struct OrientedGrid {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> points;   // camera frame, metres; NaN where there is no return
  std::vector<Eigen::Vector3f> normals;  // camera frame, unit; NaN where undefined
  size_t size() const { return size_t(width) * size_t(height); }
};

/// The axis a pixel's normal belongs to (p05 Sec. III: "X Axis", "Y Axis", "Z Axis", "None").
enum class ManhattanLabel : uint8_t { kNone = 0, kX = 1, kY = 2, kZ = 3 };

/// What a frame knows beyond its pixels.
struct ManhattanPrior {
  /// World up (the floor normal's direction) as the camera sees it, roughly: the estimate's Z axis is
  /// the hypothesis axis nearest to it. (0, -1, 0) is a level camera; a tilt below 45 degrees keeps the
  /// floor normal nearest.
  Eigen::Vector3d up_camera = Eigen::Vector3d(0.0, -1.0, 0.0);
  /// The previous frame's estimate: X and Y are the axes nearest its X and Y (yaw modulo 90 degrees).
  /// Without one, X is the horizontal axis nearest the camera's +x.
  std::optional<Eigen::Matrix3d> previous_R_cam_world;
  /// Seed of the frame's random draws: StreamSeed(experiment seed, trial id, "manhattan").
  uint64_t seed = 0;
};

/// What Estimate returns for one frame.
struct ManhattanResult {
  /// Columns: world X, Y, Z in camera coordinates (proper rotation). Identity when status is not ok.
  Eigen::Matrix3d R_cam_world = Eigen::Matrix3d::Identity();
  /// One per pixel of the grid (kNone at invalid pixels); empty when status is not ok.
  std::vector<ManhattanLabel> labels;
  Status status;
  StageTimes times;  // e.g. "hypotheses", "labels"
  /// Method-specific numbers with stable snake_case keys, e.g. {"valid_pixels", 301233}.
  std::vector<std::pair<std::string, double>> diagnostics;
};

/// A Manhattan-frame estimator. Made by its registered factory from JSON params (method_registry.h).
/// Estimate is const and keeps no state: concurrent calls on one instance are safe.
class ManhattanEstimator {
 public:
  virtual ~ManhattanEstimator() = default;
  /// The registered, stable snake_case name (e.g. "p05_msac_variant").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Never throws or crashes on bad input: an empty grid, points/normals sizes that do not match
  /// width x height, or too few valid pixels give a non-ok status naming the problem.
  virtual ManhattanResult Estimate(const OrientedGrid& grid, const ManhattanPrior& prior) const = 0;
};

/// The family's registry (family name "manhattan"); methods/p05_manhattan/register_p05.h fills it.
using ManhattanRegistry = MethodRegistry<ManhattanEstimator>;

}  // namespace perceptbench
