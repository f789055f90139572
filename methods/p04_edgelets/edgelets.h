// p04 edgelets (Sec. III-A): short straight pieces of the line segments of an image, each a centre
// point and an undirected orientation. Segments come from OpenCV's LSD (cv::createLineSegmentDetector,
// the paper's ref. [16]) or from contrib's fast line detector (cv::ximgproc::createFastLineDetector).
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::p04 {

/// One edgelet: centre in pixels (x right, y down) and orientation in [0, pi) radians (undirected:
/// LSD segments have no natural direction).
struct Edgelet {
  double x = 0, y = 0;
  double ori = 0;
};

/// The line segment detector behind the edgelets.
enum class LineDetector { kLsd, kFld };
inline std::array<std::pair<LineDetector, const char*>, 2> EnumNames(LineDetector) {
  return {{{LineDetector::kLsd, "lsd"}, {LineDetector::kFld, "fld"}}};
}

/// Where a segment's edgelets sit along it.
///  kEqual:  ceil(L / edgelet_px) equal pieces, their centres (the paper's "sampled from straight lines with
///           a maximum length"). A segment seen at another scale gets another piece count, so its centres
///           move by up to half a piece (5 px) against the scaled view's.
///  kDyadic: the points at fractions j / 2^m of the segment (0 < j < 2^m; the midpoint when m = 0), m the
///           largest level whose spacing L / 2^m is at least edgelet_px, so pieces are 10-20 px. The sets
///           of two levels are nested: a segment scaled by s in [1/2, 2] keeps at least every point of the
///           coarser level at the same fraction (scale-covariant cut positions).
enum class CutMode { kEqual, kDyadic };
inline std::array<std::pair<CutMode, const char*>, 2> EnumNames(CutMode) {
  return {{{CutMode::kEqual, "equal"}, {CutMode::kDyadic, "dyadic"}}};
}

/// Cuts each segment (x1, y1, x2, y2; pixels) of length L as `mode` says and returns the edgelets'
/// centres with the segment's orientation; segments shorter than min_px give none.
/// REQUIRES: edgelet_px > 0.
std::vector<Edgelet> CutSegments(const std::vector<cv::Vec4f>& segments, double edgelet_px, double min_px,
                                 CutMode mode = CutMode::kEqual);

/// The line segments of an 8-bit grey image. LSD runs with LSD_REFINE_STD and OpenCV's defaults; FLD
/// with OpenCV's defaults except its length threshold, which is min_px (shorter segments give no
/// edgelet anyway). InternalError when OpenCV throws.
Result<std::vector<cv::Vec4f>> DetectSegments(const cv::Mat& grey, LineDetector detector, double min_px);

/// DetectSegments then CutSegments.
Result<std::vector<Edgelet>> ExtractEdgelets(const cv::Mat& grey, LineDetector detector, double edgelet_px,
                                             double min_px, CutMode mode = CutMode::kEqual);

}  // namespace perceptbench::p04
