// Sensor sequences: what the stateful sequence methods (odometry / mapping, localization, place
// recognition; methods/api/) are fed frame by frame. A FrameSource is lazy: a frame is produced
// (rendered along a route, or read from a TUM RGB-D folder) when it is asked for, so a 10,000-frame
// sequence never sits in memory whole.
//
// Frames: world z up, metres, seconds. Camera frame x right, y down, z forward; robot base frame
// x forward, y left, z up, on the floor; laser frame as datasets/core/laser_scan.h.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/laser_scan.h"
#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench {

/// One time step of a sequence: what the sensors report, never the ground truth.
struct SequenceFrame {
  size_t index = 0;            // position in the sequence, 0-based
  double timestamp_s = 0.0;    // increasing along the sequence
  CameraIntrinsics intrinsics; // of depth and rgb; the two are registered (pixel (u, v) of one is (u, v) of the other)
  DepthImage depth;            // metres along camera z, 0 = no return; empty when the sequence has no depth
  RgbImage rgb;                // empty when the sequence has no colour
  std::optional<LaserScan> laser;         // the planar scan taken at this time, if the sequence has a laser
  Pose T_base_camera = Pose::Identity();  // camera frame -> robot base frame (fixed over a sequence)
  Pose T_base_laser = Pose::Identity();   // laser frame -> robot base frame (fixed over a sequence)
  /// Wheel odometry, T_world_base as the odometer reports it: exact at the first frame, drifting after
  /// (datasets/trajectories/odometry_model.h); empty when the sequence has no odometry.
  std::optional<Pose> odometry;
  /// The odometer lost tracking over the step into this frame (visual odometry with too few feature
  /// matches, p10 Sec. III-B): `odometry` then repeats the previous reading and carries no motion.
  bool odometry_outage = false;
};

/// A lazy sequence of frames. Not thread-safe: one source per trial, used by that trial's thread
/// (a rendered source owns its renderer).
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// A stable name for rows and messages, e.g. "office_floor" or a TUM folder's name.
  virtual std::string Name() const = 0;
  virtual size_t size() const = 0;
  /// Frame i, 0 <= i < size(). Not ok when that frame cannot be produced (a missing depth PNG, a PNG of
  /// the wrong bit depth): the message names the file; the caller records a failed row and goes on.
  virtual Result<SequenceFrame> Frame(size_t i) = 0;
  /// T_world_camera at every frame's timestamp (index-aligned with the frames), for evaluation only;
  /// empty when the sequence has no ground truth. A source whose ground truth does not cover every
  /// frame (a TUM folder whose groundtruth.txt starts after the first image) holds the covered frames
  /// only, at their timestamps: match by timestamp then (evaluators' AssociateByTimestamp).
  virtual const Trajectory& GroundTruth() const = 0;
};

/// Frames held in memory: tests and small sequences.
class InMemoryFrameSource : public FrameSource {
 public:
  InMemoryFrameSource(std::string name, std::vector<SequenceFrame> frames, Trajectory ground_truth = {})
      : name_(std::move(name)), frames_(std::move(frames)), ground_truth_(std::move(ground_truth)) {}
  std::string Name() const override { return name_; }
  size_t size() const override { return frames_.size(); }
  Result<SequenceFrame> Frame(size_t i) override {
    if (i >= frames_.size()) return InvalidInput(name_ + ": frame " + std::to_string(i) + " out of range");
    return frames_[i];
  }
  const Trajectory& GroundTruth() const override { return ground_truth_; }

 private:
  std::string name_;
  std::vector<SequenceFrame> frames_;
  Trajectory ground_truth_;
};

}  // namespace perceptbench
