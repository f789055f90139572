// Drawn test images for p04's edgelet detector: an asymmetric polygon under a known similarity among distractor
// rectangles (tests/methods/p04_edgelets/ and the timing family's tests).
#pragma once

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "methods/api/object_detector_2d.h"

namespace perceptbench::p04_drawing {

// An asymmetric filled polygon (view pixels) drawn dark on a light background.
inline const std::vector<cv::Point2d> kP04Shape = {{30, 30},  {160, 30},  {160, 60}, {100, 60}, {100, 90},
                                                   {130, 90}, {130, 130}, {50, 130}, {50, 60},  {30, 60}};

// A similarity about the origin then a translation, view pixels -> scene pixels.
struct P04Similarity {
  double angle = 0, scale = 1, tx = 0, ty = 0;
  cv::Point2d Apply(const cv::Point2d& p) const {
    return {scale * (std::cos(angle) * p.x - std::sin(angle) * p.y) + tx,
            scale * (std::sin(angle) * p.x + std::cos(angle) * p.y) + ty};
  }
};

// A width x height grey image (as 3-channel RGB) with `shape` mapped by `t` filled at grey 60 on 200, plus the given
// distractor rectangles at grey 120.
inline Sample P04Drawing(const std::string& id, int width, int height, const P04Similarity& t,
                         const std::vector<cv::Rect>& distractors) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(200, 200, 200));
  for (const cv::Rect& r : distractors) cv::rectangle(img, r, cv::Scalar(120, 120, 120), cv::FILLED);
  std::vector<cv::Point> poly;
  // 8 fractional bits keep the anti-aliased polygon exact to 1/256 px.
  for (const cv::Point2d& p : kP04Shape) {
    const cv::Point2d q = t.Apply(p);
    poly.emplace_back(int(std::lround(q.x * 256)), int(std::lround(q.y * 256)));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(60, 60, 60), cv::LINE_AA, 8);
  Sample s;
  s.id = id;
  s.rgb = RgbImage(width, height, 3);
  std::copy(img.datastart, img.dataend, s.rgb.data.begin());
  return s;
}

inline ImageBox P04ShapeBox(const P04Similarity& t) {
  ImageBox b{1e9, 1e9, -1e9, -1e9};
  for (const cv::Point2d& p : kP04Shape) {
    const cv::Point2d q = t.Apply(p);
    b.x_min = std::min(b.x_min, q.x), b.y_min = std::min(b.y_min, q.y);
    b.x_max = std::max(b.x_max, q.x), b.y_max = std::max(b.y_max, q.y);
  }
  return b;
}

inline double P04Iou(const ImageBox& a, const ImageBox& b) {
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  if (w <= 0 || h <= 0) return 0;
  return w * h / (a.width() * a.height() + b.width() * b.height() - w * h);
}

}  // namespace perceptbench::p04_drawing
