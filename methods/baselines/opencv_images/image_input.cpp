#include "methods/baselines/opencv_images/image_input.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

namespace perceptbench {

Result<cv::Mat> GreyImage(const Sample& sample, const std::string& method) {
  const std::string context = method + ": sample \"" + sample.id + "\": ";
  const RgbImage& rgb = sample.rgb;
  if (rgb.empty()) return InvalidInput(context + "no image (Sample::rgb is empty)");
  if (rgb.width < kMinImageSide || rgb.height < kMinImageSide) {
    return InvalidInput(context + "image of " + std::to_string(rgb.width) + " x " + std::to_string(rgb.height) +
                        " pixels, below " + std::to_string(kMinImageSide) + " x " + std::to_string(kMinImageSide));
  }
  if (rgb.channels != 1 && rgb.channels != 3) {
    return InvalidInput(context + "image with " + std::to_string(rgb.channels) + " channels (1 or 3 expected)");
  }
  if (rgb.data.size() != size_t(rgb.width) * rgb.height * rgb.channels) {
    return InvalidInput(context + "image data of " + std::to_string(rgb.data.size()) + " bytes for " +
                        std::to_string(rgb.width) + " x " + std::to_string(rgb.height) + " x " +
                        std::to_string(rgb.channels));
  }
  if (!sample.depth.empty() && (sample.depth.width != rgb.width || sample.depth.height != rgb.height)) {
    return InvalidInput(context + "depth image of " + std::to_string(sample.depth.width) + " x " +
                        std::to_string(sample.depth.height) + " pixels for an image of " + std::to_string(rgb.width) +
                        " x " + std::to_string(rgb.height));
  }
  const cv::Mat view(rgb.height, rgb.width, rgb.channels == 3 ? CV_8UC3 : CV_8UC1,
                     const_cast<uint8_t*>(rgb.data.data()));
  cv::Mat grey;
  if (rgb.channels == 3) {
    cv::cvtColor(view, grey, cv::COLOR_RGB2GRAY);
  } else {
    grey = view.clone();
  }
  return grey;
}

void SetKeypointPosition(const Sample& sample, Keypoint* keypoint) {
  if (sample.depth.empty() || !sample.intrinsics.has_value()) return;
  const int u = static_cast<int>(std::lround(keypoint->u));
  const int v = static_cast<int>(std::lround(keypoint->v));
  if (u < 0 || v < 0 || u >= sample.depth.width || v >= sample.depth.height) return;
  const float z = sample.depth.at(u, v);
  if (!(z > 0.0f) || !std::isfinite(z)) return;
  const CameraIntrinsics& k = *sample.intrinsics;
  keypoint->x = static_cast<float>((keypoint->u - k.cx) * z / k.fx);
  keypoint->y = static_cast<float>((keypoint->v - k.cy) * z / k.fy);
  keypoint->z = z;
}

}  // namespace perceptbench
