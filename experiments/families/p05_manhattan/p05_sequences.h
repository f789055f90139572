// What both p05 families (p05_manhattan: Fig. 8 and the clutter sweep; p05_normals: Fig. 3) read of
// the sensor and how they render it: every frame_step-th pose of a planned tour, Kinect v1 intrinsics
// scaled to the camera size, the Kinect noise model with its range raised to the paper's 7 m.
#pragma once

#include "experiments/families/sequence_odometry/odometry_family.h"
#include "experiments/spec/config_node.h"
#include "renderers/sequences/rendered_sequence.h"

namespace perceptbench::experiments::p05fam {

/// The keys frame_step, camera: {width, height}, noise: {model: kinect|none, max_range_m}.
struct P05Sensor {
  int frame_step = 4;             // paper Sec. IV: "every 4th frame" of the 25 fps stream is processed
  int width = 640, height = 480;  // Kinect v1 native resolution (the paper's sensor)
  bool kinect_noise = true;       // the Nguyen 2012 model (renderers/sensors/kinect_model.h)
  // Issue 21: the Kinect model's 4 m cutoff raised to 7 m, so the far, noisy returns whose normals
  // the paper calls bogus at 5 m reach the estimator.
  double max_range_m = 7.0;

  CameraIntrinsics Intrinsics() const { return CameraIntrinsics::KinectV1(width, height); }
  /// The rendered sequence's params; `truth_images` as RenderedSequenceParams'.
  RenderedSequenceParams RenderParams(bool truth_images) const;
};

/// Reads the sensor keys of `root` (errors at file:line:col).
Status ReadP05Sensor(const ConfigNode& root, P05Sensor* sensor);

/// A family's trials: per sequence its processed poses (PlanSequence, then every frame_step-th) and
/// trial id "sequence=<name>". REQUIRES: the sequences plan (the params readers check it).
struct ProcessedTours {
  ProcessedTours(const std::vector<odometry::SequenceSpec>& sequences, uint64_t seed, int frame_step);
  std::vector<odometry::PlannedSequence> planned;
  std::vector<std::string> ids;
};

}  // namespace perceptbench::experiments::p05fam
