// PNG encoding of images in memory, for files a run writes (per-trial artifacts, BOP rgb images), and
// reading the colour image files users bring (TUM folders, product photos). OpenCV stays in the .cpp.
#pragma once

#include <string>

#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench {

/// The PNG file bytes of an 8-bit RGB image (3 channels, checked); deterministic for equal images.
Result<std::string> EncodeRgbPng(const RgbImage& rgb);

/// An 8-bit colour image file (whatever cv::imread decodes: PNG, JPEG, BMP, ...) as RGB. NotFound /
/// InvalidInput naming the file when it is missing or does not decode.
Result<RgbImage> ReadRgbImageFile(const std::string& path);

}  // namespace perceptbench
