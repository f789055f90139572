#include "datasets/image_png.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace perceptbench {

Result<std::string> EncodeRgbPng(const RgbImage& rgb) {
  PB_CHECK(rgb.channels == 3);
  cv::Mat bgr(rgb.height, rgb.width, CV_8UC3);
  for (int v = 0; v < rgb.height; ++v) {
    auto* row = bgr.ptr<uint8_t>(v);
    const uint8_t* src = rgb.data.data() + size_t(v) * rgb.width * 3;
    for (int u = 0; u < rgb.width; ++u) {  // RGB -> OpenCV's BGR
      row[3 * u + 0] = src[3 * u + 2];
      row[3 * u + 1] = src[3 * u + 1];
      row[3 * u + 2] = src[3 * u + 0];
    }
  }
  std::vector<uchar> png;
  try {
    if (!cv::imencode(".png", bgr, png)) return InternalError("PNG encoding failed");
  } catch (const cv::Exception& e) {
    return InternalError(std::string("PNG encoding failed: ") + e.what());
  }
  return std::string(png.begin(), png.end());
}

Result<RgbImage> ReadRgbImageFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return NotFound(path + ": no such file");
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return InvalidInput(path + ": cannot decode: " + e.what());
  }
  if (bgr.empty()) return InvalidInput(path + ": cannot decode (not an image OpenCV reads)");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  RgbImage out(rgb.cols, rgb.rows, 3);
  for (int v = 0; v < rgb.rows; ++v) std::copy_n(rgb.ptr<uint8_t>(v), size_t(rgb.cols) * 3, &out.data[size_t(v) * rgb.cols * 3]);
  return out;
}

}  // namespace perceptbench
