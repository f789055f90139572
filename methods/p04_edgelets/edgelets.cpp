#include "methods/p04_edgelets/edgelets.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/fast_line_detector.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "datasets/core/check.h"

namespace perceptbench::p04 {

namespace {

// The fractions along a segment of length L where its edgelets sit (CutMode).
std::vector<double> CutFractions(double length, double edgelet_px, CutMode mode) {
  std::vector<double> t;
  if (mode == CutMode::kEqual) {
    const int pieces = std::max(1, int(std::ceil(length / edgelet_px - 1e-9)));
    for (int k = 0; k < pieces; ++k) t.push_back((k + 0.5) / pieces);
    return t;
  }
  int parts = 1;  // 2^m
  while (length / (2 * parts) >= edgelet_px) parts *= 2;
  if (parts == 1) return {0.5};
  for (int j = 1; j < parts; ++j) t.push_back(double(j) / parts);
  return t;
}

}  // namespace

std::vector<Edgelet> CutSegments(const std::vector<cv::Vec4f>& segments, double edgelet_px, double min_px,
                                 CutMode mode) {
  PB_CHECK(edgelet_px > 0);
  std::vector<Edgelet> out;
  for (const cv::Vec4f& s : segments) {
    const double dx = double(s[2]) - s[0], dy = double(s[3]) - s[1];
    const double length = std::hypot(dx, dy);
    if (!(length >= min_px) || length <= 0) continue;
    double ori = std::atan2(dy, dx);
    if (ori < 0) ori += M_PI;
    if (ori >= M_PI) ori -= M_PI;
    for (double t : CutFractions(length, edgelet_px, mode)) out.push_back({s[0] + t * dx, s[1] + t * dy, ori});
  }
  return out;
}

Result<std::vector<cv::Vec4f>> DetectSegments(const cv::Mat& grey, LineDetector detector, double min_px) {
  std::vector<cv::Vec4f> segments;
  try {
    if (detector == LineDetector::kLsd) {
      cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
      lsd->detect(grey, segments);
    } else {
      cv::Ptr<cv::ximgproc::FastLineDetector> fld =
          cv::ximgproc::createFastLineDetector(int(std::floor(min_px)));
      fld->detect(grey, segments);
    }
  } catch (const std::exception& e) {
    return InternalError(std::string("line segment detection: OpenCV: ") + e.what());
  }
  return segments;
}

Result<std::vector<Edgelet>> ExtractEdgelets(const cv::Mat& grey, LineDetector detector, double edgelet_px,
                                             double min_px, CutMode mode) {
  Result<std::vector<cv::Vec4f>> segments = DetectSegments(grey, detector, min_px);
  if (!segments.ok()) return segments.status();
  return CutSegments(segments.value(), edgelet_px, min_px, mode);
}

}  // namespace perceptbench::p04
