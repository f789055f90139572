#include "tests/methods/conformance/image_conformance_data.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "datasets/core/check.h"
#include "datasets/textures/label_artwork.h"

namespace perceptbench::testing {
namespace {

// The 2 x 3 matrix mapping unwarped pixels to warped ones.
cv::Mat WarpMatrix(const ImageWarp& warp, int width, int height) {
  const cv::Point2f centre((width - 1) / 2.0f, (height - 1) / 2.0f);
  return cv::getRotationMatrix2D(centre, warp.angle_deg, warp.scale);
}

}  // namespace

Sample ArtworkImageSample(const std::string& id, uint64_t seed, int width, int height) {
  Result<RgbImage> art = textures::MakeLabelArtwork(textures::ArtworkStyle::kRich, width, height, seed);
  PB_CHECK(art.ok()) << art.status().message();
  Sample s;
  s.id = id;
  s.rgb = std::move(art).value();
  return s;
}

RgbImage WarpedImage(const RgbImage& image, const ImageWarp& warp) {
  PB_CHECK(image.channels == 3);
  const cv::Mat in(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.data.data()));
  cv::Mat out;
  cv::warpAffine(in, out, WarpMatrix(warp, image.width, image.height), in.size(), cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT, cv::Scalar(128, 128, 128));
  out.convertTo(out, CV_8UC3, warp.gain);
  RgbImage result(image.width, image.height, 3);
  std::copy(out.datastart, out.dataend, result.data.begin());
  return result;
}

std::optional<evaluators::ImagePoint> WarpPoint(const ImageWarp& warp, int width, int height, bool inverse,
                                                const evaluators::ImagePoint& p) {
  cv::Mat m = WarpMatrix(warp, width, height);
  if (inverse) {
    cv::Mat inv;
    cv::invertAffineTransform(m, inv);
    m = inv;
  }
  const double u = m.at<double>(0, 0) * p.u + m.at<double>(0, 1) * p.v + m.at<double>(0, 2);
  const double v = m.at<double>(1, 0) * p.u + m.at<double>(1, 1) * p.v + m.at<double>(1, 2);
  if (u < 0 || v < 0 || u > width - 1 || v > height - 1) return std::nullopt;
  return evaluators::ImagePoint{u, v};
}

RgbImage ResizedImage(const RgbImage& image, int width, int height) {
  PB_CHECK(image.channels == 3 && width > 0 && height > 0);
  const cv::Mat in(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.data.data()));
  cv::Mat out;
  const bool shrink = width < image.width;
  cv::resize(in, out, cv::Size(width, height), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  RgbImage result(width, height, 3);
  std::copy(out.datastart, out.dataend, result.data.begin());
  return result;
}

RgbImage PastedImage(const RgbImage& background, const RgbImage& patch, int x, int y) {
  PB_CHECK(background.channels == 3 && patch.channels == 3);
  PB_CHECK(x >= 0 && y >= 0 && x + patch.width <= background.width && y + patch.height <= background.height);
  RgbImage out = background;
  for (int v = 0; v < patch.height; ++v) {
    for (int u = 0; u < patch.width; ++u) {
      for (int c = 0; c < 3; ++c) out.at(x + u, y + v, c) = patch.at(u, v, c);
    }
  }
  return out;
}

std::vector<LabeledSample> ArtworkDatabase(int count, uint64_t first_seed, int width, int height) {
  std::vector<LabeledSample> database;
  for (int i = 0; i < count; ++i) {
    const uint64_t seed = first_seed + static_cast<uint64_t>(i);
    const std::string label = "artwork_" + std::to_string(seed);
    database.push_back({ArtworkImageSample(label + "/view", seed, width, height), label});
  }
  return database;
}

}  // namespace perceptbench::testing
