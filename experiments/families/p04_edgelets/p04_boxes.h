// The boxes of the "p04_edgelet_detection" family's truth and detections columns (p04_family.h), and of its real
// test scenes (p04_osd.h).
#pragma once

#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::experiments::p04 {

/// A box of the truth / detections columns: "label score x0 y0 x1 y1 flag" joined by ';' (flag: ignore for the
/// truth, unused 0 for detections; pixels, continuous coordinates). Lossless for the report's needs (%.6g).
struct BoxRecord {
  std::string label;
  double score = 0;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool flag = false;
};
std::string EncodeBoxes(const std::vector<BoxRecord>& boxes);
Result<std::vector<BoxRecord>> DecodeBoxes(const std::string& text);

}  // namespace perceptbench::experiments::p04
