// Camera effects applied to a clean RGB render after rendering (issue 15): defocus blur, motion blur,
// exposure, sensor noise, gamma and JPEG compression. Like the depth sensor models, the renderer stays
// deterministic and noise-free; the only random draw (sensor noise) comes from the caller's seed.
//
// Pipeline, per channel, on the render's linear signal x = byte / 255 (renderers/osmesa writes linear
// shaded albedo, no gamma), in this order (optics, then the sensor, then the image pipeline):
//  1. defocus:   x <- x * D_r, D_r the pillbox of radius r px: weight 1 / N on the N pixels whose centre
//                is within r of the kernel centre (geometric-optics circle of confusion);
//  2. motion:    x <- x * M_{L,a}, M the box along a segment of length L px at angle a (degrees from
//                image +x towards +y, i.e. clockwise on screen), centred: 16 ceil(L) samples at
//                t_k = (k + 1/2) L / K - L / 2 deposited on their nearest pixel, normalised (a uniform
//                exposure during a linear motion);
//     both with replicated borders (cv::filter2D, BORDER_REPLICATE);
//  3. exposure:  x <- 2^ev x;
//  4. noise:     x <- x + sqrt(max(x, 0) / full_well_e + read_noise^2) n, n ~ N(0, 1) per pixel and
//                channel from Rng(seed): the Poisson-Gaussian model in its Gaussian approximation
//                (Foi et al., IEEE TIP 2008, Eq. 1-3; x in units of full scale);
//  5. clipping and gamma: y = clamp(x, 0, 1)^(1 / gamma), byte = round(255 y);
//  6. JPEG:      the bytes through OpenCV's JPEG encoder at jpeg_quality and back (libjpeg, 4:2:0).
// Each stage is off at its default (radius 0, length 0, ev 0, full_well 0 and read_noise 0, gamma 1,
// quality 0), so the default params return the input bytes unchanged.
#pragma once

#include <cstdint>

#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench {

struct CameraEffectsParams {
  double defocus_radius_px = 0.0;  // pillbox radius, pixels; 0 = sharp
  double motion_length_px = 0.0;   // blur segment length, pixels; 0 = still
  double motion_angle_deg = 0.0;   // degrees from image +x towards +y
  double exposure_ev = 0.0;        // stops: the signal is multiplied by 2^ev
  double full_well_e = 0.0;        // electrons at full scale (shot noise variance x / full_well); 0 = no shot noise
  double read_noise = 0.0;         // read-noise sigma in units of full scale (0.01 = 2.55 of 255); 0 = none
  double gamma = 1.0;              // display gamma of the encoding y = x^(1 / gamma); 1 = linear output
  int jpeg_quality = 0;            // 1-100 (OpenCV IMWRITE_JPEG_QUALITY); 0 = no compression
  /// Names the bad field (radius in [0, 50], length in [0, 200], |ev| <= 10, full_well_e 0 or in
  /// [10, 1e7], read_noise in [0, 1], gamma in [0.2, 5], jpeg_quality in [0, 100]).
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("defocus_radius_px", defocus_radius_px);
    f("motion_length_px", motion_length_px);
    f("motion_angle_deg", motion_angle_deg);
    f("exposure_ev", exposure_ev);
    f("full_well_e", full_well_e);
    f("read_noise", read_noise);
    f("gamma", gamma);
    f("jpeg_quality", jpeg_quality);
  }
};

/// The defocus kernel D_r (row-major, side 2 ceil(r) + 1, sums to 1); 1x1 {1} for r < 0.5.
Image<float> DefocusKernel(double radius_px);
/// The motion kernel M_{L,a} (row-major, odd side, sums to 1); 1x1 {1} for L < 1e-6.
Image<float> MotionKernel(double length_px, double angle_deg);

/// The effects above applied to an 8-bit RGB image (3 channels, checked: InvalidInput otherwise).
/// Deterministic for (rgb, params, seed); pass seed = StreamSeed(experiment, trial, "camera_effects").
Result<RgbImage> ApplyCameraEffects(const RgbImage& rgb, const CameraEffectsParams& params, uint64_t seed);

/// `rgb` (8-bit, 3 channels, checked) resampled by `scale` in (0, 1] with OpenCV's area interpolation:
/// a lower-resolution photo of the same scene, each side round(side * scale) and at least 8 pixels.
RgbImage Downscaled(const RgbImage& rgb, double scale);

}  // namespace perceptbench
