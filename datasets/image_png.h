// PNG encoding of images in memory (OpenCV stays in the .cpp), for files a run writes: per-trial
// artifacts, BOP rgb images.
#pragma once

#include <string>

#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench {

/// The PNG file bytes of an 8-bit RGB image (3 channels, checked); deterministic for equal images.
Result<std::string> EncodeRgbPng(const RgbImage& rgb);

}  // namespace perceptbench
