#include "datasets/image_png.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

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

}  // namespace perceptbench
