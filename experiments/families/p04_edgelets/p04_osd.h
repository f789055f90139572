// Real test data for the "p04_edgelet_detection" family (experiments/p04_edgelets/osd_real.yaml): scenes of the
// modified Object Segmentation Database (datasets/real/osd.h; <data root>/osd) instead of rendered images. The
// detectors learn every ground-truth object of the training scenes (each object one view: its box plus
// crop_margin_px, grey outside its segment as the rendered views' background, depth on the segment) and detect
// in the test scenes, whose truth is every object's segment box. The database does not name its objects across
// scenes, so detection is scored class-agnostically: every view and every truth box has the one label
// kOsdObjectLabel, and a detection is right where it covers any object at the IoU threshold.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/image.h"
#include "renderers/views/image_truth.h"  // BinaryMask
#include "datasets/core/status.h"
#include "datasets/real/osd.h"
#include "experiments/families/p04_edgelets/p04_boxes.h"
#include "experiments/spec/config_node.h"
#include "methods/api/sample.h"

namespace perceptbench::experiments::p04 {

/// The label of every OSD view and truth box.
inline constexpr const char* kOsdObjectLabel = "osd_object";

/// The `osd:` block: {split: learn | test (default learn), train: [scene indices], test: [scene indices]}.
struct P04OsdData {
  std::string split = "learn";
  std::vector<OsdSceneInfo> train, test;  // present in the data root (checked when read)
  OsdCard card;
};

/// Reads `osd:`; every listed scene must be a file of the split under the data root's card folder. Errors name
/// file:line:col (a missing database names the data root it looked in).
Status ReadP04Osd(const ConfigNode& osd, P04OsdData* data);

/// One training view per ground-truth object of each training scene (ids "<scene>/object_<k>").
Result<std::vector<LabeledSample>> OsdTrainingViews(const P04OsdData& data, int crop_margin_px);

/// A test scene as an image: rgb and depth (metres, 0 = none) of the organized cloud, the truth boxes
/// (label kOsdObjectLabel, score 1 = visible fraction unknown, flag false), the union of the objects' pixels and
/// the mean camera-to-object distance (metres: the mean over the objects with depth of their points' mean depth; 0
/// when none has any).
struct OsdTestImage {
  Sample sample;
  std::vector<BoxRecord> truth;
  BinaryMask objects;
  double distance_m = 0;
};
Result<OsdTestImage> LoadOsdTestImage(const P04OsdData& data, const OsdSceneInfo& scene);

}  // namespace perceptbench::experiments::p04
