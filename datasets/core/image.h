// Plain row-major images shared by renderers, sensor models and methods (no OpenCV in the data model).
#pragma once

#include <cstdint>
#include <vector>

#include "datasets/core/check.h"

namespace perceptbench {

/// Row-major image with `channels` interleaved values per pixel; pixel (u, v) = column u, row v.
template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  Image() = default;
  Image(int w, int h, int c, T fill = T{}) : width(w), height(h), channels(c), data(size_t(w) * h * c, fill) {}

  bool empty() const { return data.empty(); }
  T& at(int u, int v, int c = 0) {
    PB_CHECK(u >= 0 && u < width && v >= 0 && v < height && c >= 0 && c < channels);
    return data[(size_t(v) * width + u) * channels + c];
  }
  const T& at(int u, int v, int c = 0) const {
    PB_CHECK(u >= 0 && u < width && v >= 0 && v < height && c >= 0 && c < channels);
    return data[(size_t(v) * width + u) * channels + c];
  }
};

/// Depth in metres along the camera z axis; 0 = no return.
using DepthImage = Image<float>;
/// 8-bit RGB, 3 channels.
using RgbImage = Image<uint8_t>;
/// Instance id per pixel (0 = background), 1 channel.
using MaskImage = Image<uint16_t>;
/// Unit normals in the camera frame, 3 channels (0,0,0 where depth is 0).
using NormalImage = Image<float>;

}  // namespace perceptbench
