#include "renderers/sensors/camera_effects.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"

namespace perceptbench {
namespace {

cv::Mat KernelMat(const Image<float>& k) {
  return cv::Mat(k.height, k.width, CV_32F, const_cast<float*>(k.data.data())).clone();
}

// Stages 1-2: the blur kernels, in place on a CV_32FC3 image.
void Blur(const CameraEffectsParams& p, cv::Mat* x) {
  if (p.defocus_radius_px >= 0.5) {
    cv::filter2D(*x, *x, -1, KernelMat(DefocusKernel(p.defocus_radius_px)), cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  }
  if (p.motion_length_px > 1e-6) {
    cv::filter2D(*x, *x, -1, KernelMat(MotionKernel(p.motion_length_px, p.motion_angle_deg)), cv::Point(-1, -1), 0,
                 cv::BORDER_REPLICATE);
  }
}

// Stages 3-5: exposure, noise, clipping and gamma, to bytes.
void Expose(const CameraEffectsParams& p, uint64_t seed, const cv::Mat& x, RgbImage* out) {
  const double gain = std::exp2(p.exposure_ev);
  const bool noisy = p.full_well_e > 0 || p.read_noise > 0;
  const double inv_well = p.full_well_e > 0 ? 1.0 / p.full_well_e : 0.0, read_var = p.read_noise * p.read_noise;
  Rng rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const float* in = x.ptr<float>();
  for (size_t i = 0; i < out->data.size(); ++i) {
    double v = gain * in[i];
    if (noisy) v += std::sqrt(std::max(v, 0.0) * inv_well + read_var) * normal(rng);
    v = std::clamp(v, 0.0, 1.0);
    if (p.gamma != 1.0) v = std::pow(v, 1.0 / p.gamma);
    out->data[i] = uint8_t(std::lround(255.0 * v));
  }
}

// Stage 6: JPEG round trip (OpenCV's RGB <-> BGR order handled here).
Status Jpeg(int quality, RgbImage* img) {
  cv::Mat rgb(img->height, img->width, CV_8UC3, img->data.data()), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  if (!cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    return InternalError("camera effects: JPEG encoding failed");
  }
  const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (decoded.rows != img->height || decoded.cols != img->width)
    return InternalError("camera effects: JPEG decoding failed");
  cv::cvtColor(decoded, rgb, cv::COLOR_BGR2RGB);
  return Status::Ok();
}

}  // namespace

Status CameraEffectsParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("defocus_radius_px", defocus_radius_px, 0, 50));
  PB_RETURN_IF_ERROR(params::RequireInRange("motion_length_px", motion_length_px, 0, 200));
  PB_RETURN_IF_ERROR(params::RequireFinite("motion_angle_deg", motion_angle_deg));
  PB_RETURN_IF_ERROR(params::RequireInRange("exposure_ev", exposure_ev, -10, 10));
  if (full_well_e != 0) PB_RETURN_IF_ERROR(params::RequireInRange("full_well_e", full_well_e, 10, 1e7));
  PB_RETURN_IF_ERROR(params::RequireInRange("read_noise", read_noise, 0, 1));
  PB_RETURN_IF_ERROR(params::RequireInRange("gamma", gamma, 0.2, 5));
  return params::RequireInRange("jpeg_quality", jpeg_quality, 0, 100);
}

Image<float> DefocusKernel(double radius_px) {
  if (!(radius_px >= 0.5)) return Image<float>(1, 1, 1, 1.0f);
  const int half = int(std::ceil(radius_px)), side = 2 * half + 1;
  Image<float> k(side, side, 1, 0.0f);
  int inside = 0;
  for (int v = -half; v <= half; ++v) {
    for (int u = -half; u <= half; ++u) inside += u * u + v * v <= radius_px * radius_px;
  }
  for (int v = -half; v <= half; ++v) {
    for (int u = -half; u <= half; ++u) {
      if (u * u + v * v <= radius_px * radius_px) k.at(u + half, v + half) = 1.0f / inside;
    }
  }
  return k;
}

Image<float> MotionKernel(double length_px, double angle_deg) {
  if (!(length_px > 1e-6)) return Image<float>(1, 1, 1, 1.0f);
  const int half = int(std::ceil(length_px / 2)), side = 2 * half + 1;
  Image<float> k(side, side, 1, 0.0f);
  const int samples = 16 * int(std::ceil(length_px));
  const double a = angle_deg * M_PI / 180.0, du = std::cos(a), dv = std::sin(a);
  for (int s = 0; s < samples; ++s) {
    const double t = (s + 0.5) * length_px / samples - 0.5 * length_px;
    const int u = std::clamp(int(std::lround(t * du)), -half, half),
              v = std::clamp(int(std::lround(t * dv)), -half, half);
    k.at(u + half, v + half) += 1.0f / samples;
  }
  return k;
}

Result<RgbImage> ApplyCameraEffects(const RgbImage& rgb, const CameraEffectsParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate().WithContext("camera effects"));
  if (rgb.channels != 3 || rgb.empty() || rgb.data.size() != size_t(rgb.width) * rgb.height * 3) {
    return InvalidInput("camera effects: expected a non-empty 3-channel RGB image");
  }
  cv::Mat x;
  cv::Mat(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data())).convertTo(x, CV_32FC3, 1.0 / 255);
  Blur(params, &x);
  RgbImage out(rgb.width, rgb.height, 3);
  Expose(params, seed, x, &out);
  if (params.jpeg_quality > 0) PB_RETURN_IF_ERROR(Jpeg(params.jpeg_quality, &out));
  return out;
}

RgbImage Downscaled(const RgbImage& rgb, double scale) {
  PB_CHECK(rgb.channels == 3 && scale > 0 && scale <= 1);
  const int w = std::max(8, static_cast<int>(std::lround(rgb.width * scale)));
  const int h = std::max(8, static_cast<int>(std::lround(rgb.height * scale)));
  cv::Mat src(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data()));
  RgbImage out(w, h, 3);
  cv::Mat dst(h, w, CV_8UC3, out.data.data());
  cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace perceptbench
