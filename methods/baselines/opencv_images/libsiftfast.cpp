#include "methods/baselines/opencv_images/libsiftfast.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "datasets/core/param_checks.h"

#ifdef PB_HAVE_LIBSIFTFAST
#include "methods/baselines/opencv_images/libsiftfast_c_api.h"
#endif

namespace perceptbench {

Status LibSiftFastParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("scales_per_octave", scales_per_octave, 1, 10));
  if (!LibSiftFastAvailable()) {
    return Unavailable("libsiftfast: perceptbench was built without it (CMake did not find libotbsiftfast-8.1; "
                       "scripts/setup.sh installs Debian's libotbsiftfast-8.1-1, then rebuild)");
  }
  return Status::Ok();
}

#ifdef PB_HAVE_LIBSIFTFAST

bool LibSiftFastAvailable() { return true; }

Status LibSiftFastDetectAndCompute(const cv::Mat& grey, const LibSiftFastParams& params,
                                   std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) {
  if (grey.type() != CV_8UC1 || grey.empty()) return InvalidInput("libsiftfast: needs a non-empty 8-bit grey image");
  static std::mutex library;  // the library's image and buffer pools are global
  const std::lock_guard<std::mutex> lock(library);
  SiftFastImage image = CreateImage(grey.rows, grey.cols);
  for (int r = 0; r < grey.rows; ++r) {
    const uint8_t* row = grey.ptr<uint8_t>(r);
    float* out = image->pixels + size_t(r) * image->stride;
    for (int c = 0; c < grey.cols; ++c) out[c] = row[c] / 255.0f;  // the library's [0, 1] (its ReadPGM)
  }
  const ::Keypoint first = GetKeypoints(image, static_cast<unsigned>(params.scales_per_octave));
  int n = 0;
  for (::Keypoint k = first; k != nullptr; k = k->next) ++n;
  keypoints->clear();
  keypoints->reserve(n);
  descriptors->create(n, 128, CV_32F);
  int i = 0;
  for (::Keypoint k = first; k != nullptr; k = k->next, ++i) {
    float deg = -k->ori * float(180.0 / M_PI);
    if (deg < 0) deg += 360.0f;
    if (deg >= 360.0f) deg -= 360.0f;
    keypoints->emplace_back(cv::Point2f(k->col, k->row), 2.0f * k->scale, deg, 0.0f);
    float* row = descriptors->ptr<float>(i);
    for (int d = 0; d < 128; ++d) row[d] = std::min(255.0f, std::round(k->descrip[d] * 512.0f));
  }
  FreeKeypoints(first);
  DestroyAllImages();
  return Status::Ok();
}

#else

bool LibSiftFastAvailable() { return false; }

Status LibSiftFastDetectAndCompute(const cv::Mat&, const LibSiftFastParams& params, std::vector<cv::KeyPoint>*,
                                   cv::Mat*) {
  return params.Validate();
}

#endif

}  // namespace perceptbench
