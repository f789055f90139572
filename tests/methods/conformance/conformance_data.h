// Shared test data for the method conformance suites: views of clearly different procedural CAD
// models rendered with the real OSMesa renderer (rendered once per process, then shared).
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/sample.h"

namespace perceptbench::testing {

struct ClassificationData {
  std::vector<std::string> labels;      // the categories, in render order
  std::vector<LabeledSample> training;  // icosahedron-vertex views (L = 1: 42 per model)
  std::vector<LabeledSample> held_out;  // icosahedron-face-centre views (L = 0), between training views
};

/// Ball, torus and bowl (variant 0, seed 1) seen from 0.8 m by a 320 x 240 Kinect-like camera,
/// noise-free, colour on; clouds organized in the camera frame with NaN where nothing was hit.
/// Rendered on first use (about a second); an error when OSMesa is unavailable.
const Result<ClassificationData>& ClassificationConformanceData();

}  // namespace perceptbench::testing
