// Readers for experiment-file blocks that several task families share (views, camera, categories),
// so every family validates them the same way and names the same file:line:col on error.
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/spec/config_node.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments {

/// A views block: {kind, level, radius_m, count, elevation_deg}; keys absent keep *views' values.
Status ReadViewSampling(const ConfigNode& node, ViewSamplingParams* views);

/// A camera block: {width, height} in pixels (Kinect v1 field of view at that size).
Status ReadCameraSize(const ConfigNode& node, int* width, int* height);

/// A list of procedural CAD categories; an unknown name is an error at its own list element.
Result<std::vector<std::string>> ReadCategories(const ConfigNode& list);

}  // namespace perceptbench::experiments
