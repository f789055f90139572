// Task family "detection_2d": an image (and optionally its depth) in, labelled boxes with scores out,
// optionally with a 6-DOF pose (p04's edgelet constellations, template matching baselines). Boxes
// follow experiments/evaluators/detection_metrics.h: continuous pixel coordinates (x right, y down),
// the box spans [x_min, x_max) x [y_min, y_max).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

struct ImageBox {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // pixels
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

/// One detection.
struct Detection2d {
  std::string label;
  ImageBox box;
  /// Higher is more confident; comparable within one method only (template matching: the normalised
  /// correlation in [-1, 1]).
  double score = 0.0;
  /// Sample::id of the training image (template) that produced the detection; empty when none.
  std::string template_id;
  /// Object pose in the camera frame (model -> camera, metres) when the method estimates one.
  std::optional<Pose> T_cam_obj;
};

/// What Detect returns. On failure `status` is not ok and `detections` is empty; no detection on a
/// usable image is ok.
struct DetectionResult {
  /// Sorted by decreasing score (ties by label, then x_min, then y_min).
  std::vector<Detection2d> detections;
  Status status;
  StageTimes times;
};

/// A 2D detector. Made by its registered factory from JSON params.
///
/// Training: labelled images of the objects (each sample's rgb is one view / template; its depth
/// and intrinsics, when present, may be used). Thread safety: Train must not run concurrently with
/// anything else on the object; after it returned, Detect is const and may be called concurrently.
class ObjectDetector2d {
 public:
  virtual ~ObjectDetector2d() = default;
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Learns the labelled views (replacing any previous training). Bad input (no views, an empty label,
  /// an image the method cannot use) is an error naming the sample id; on error the previous state is
  /// kept.
  virtual Status Train(const std::vector<LabeledSample>& views) = 0;
  /// Detects trained objects in one image. A call before a successful Train or an unusable image gives
  /// a non-ok status, never a throw or a crash.
  virtual DetectionResult Detect(const Sample& image) const = 0;
};

}  // namespace perceptbench
