// Kinect v1 colour camera noise, applied to a clean RGB render after rendering (seeded); the depth
// model (kinect_model.h) leaves the colour image as rendered.
//
// Model, on the render's linear signal x_c = byte / 255 (renderers/osmesa writes linear shaded albedo):
//  1. sensor response: s_c = x_c / g_c, with g_c the white-balance gain of channel c (green = 1 by
//     convention); the sensor saturates at s = 1, so a channel with g_c < 1 clips at x_c = g_c.
//  2. colour filter array: with `demosaic`, pixel (u, v) samples only its CFA colour (the Bayer
//     pattern below, 2x2 tile starting at (0, 0)); without, every pixel samples all three channels
//     (a three-chip camera; the noise stage alone).
//  3. shot and read noise: s <- s + sqrt(max(s, 0) / full_well_e + (read_noise_e / full_well_e)^2) n,
//     n ~ N(0, 1) per sample from Rng(seed), in raster order (Poisson-Gaussian model in its Gaussian
//     approximation, Foi et al., IEEE TIP 2008, Eq. 1-3; s in units of full scale), then s <- min(s, 1).
//  4. bilinear demosaicing: the value of channel c at (u, v) is the pixel's own sample when its CFA
//     colour is c, else the mean of the samples of colour c in its 3x3 neighbourhood (inside the image):
//     4 edge neighbours for green at red/blue, 2 for red/blue at green, 4 diagonals for red at blue.
//  5. white balance and output: y_c = clamp(g_c s_c, 0, 1), byte = round(255 y_c) (linear, like the
//     render; camera_effects.h adds a display gamma where wanted).
// On a flat image of value x and demosaic off, the output of channel c has mean x (below saturation)
// and variance g_c x / full_well_e + g_c^2 (read_noise_e / full_well_e)^2 in units of full scale, plus
// the byte rounding's 1/12 LSB^2; with demosaic, an interpolated channel averages k independent
// samples and its variance is 1/k of that.
#pragma once

#include <array>
#include <cstdint>
#include <utility>

#include "datasets/core/image.h"
#include "datasets/core/status.h"

namespace perceptbench {

struct KinectRgbParams {
  // The 2x2 CFA tile, row-major from (0, 0): GRBG = G R on row 0, B G on row 1.
  enum class BayerPattern { kGrbg, kRggb, kGbrg, kBggr };
  // libfreenect (src/cameras.c, convert_bayer_to_rgb) demosaics the Kinect v1's raw colour stream as
  // GRBG; the pattern changes which neighbours a pixel interpolates from, not the noise level.
  BayerPattern pattern = BayerPattern::kGrbg;
  bool demosaic = true;  // false: every pixel samples all channels (step 2 of the file comment)
  // Electrons at full scale, after the analog gain. Not given by the paper or a datasheet we hold for
  // the Kinect v1 colour sensor (Aptina MT9M112, 2.8 um pixels, iFixit teardown); 8000 e- is ~1000 e-
  // per um^2 of pixel area, the full-well density of CMOS pixels of that generation. 0 = no shot noise.
  double full_well_e = 8000.0;
  // Read noise sigma, electrons; not given either: 5 e- is the order of CMOS read noise of that
  // generation at unity gain. 0 = none.
  double read_noise_e = 5.0;
  // White-balance gains (step 1). Not measured for the Kinect; unity = a sensor whose channels respond
  // equally to the scene's illuminant, so the default adds no channel-dependent noise.
  double wb_gain_r = 1.0;
  double wb_gain_g = 1.0;
  double wb_gain_b = 1.0;

  /// Ok, or a message naming the bad field (full_well_e 0 or in [10, 1e7], read_noise_e in [0, 1000],
  /// gains in [0.25, 8]).
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("pattern", pattern);
    f("demosaic", demosaic);
    f("full_well_e", full_well_e);
    f("read_noise_e", read_noise_e);
    f("wb_gain_r", wb_gain_r);
    f("wb_gain_g", wb_gain_g);
    f("wb_gain_b", wb_gain_b);
  }
};

/// The names of KinectRgbParams::BayerPattern in experiment files and JSON (params codec).
inline std::array<std::pair<KinectRgbParams::BayerPattern, const char*>, 4> EnumNames(KinectRgbParams::BayerPattern) {
  return {{{KinectRgbParams::BayerPattern::kGrbg, "grbg"},
           {KinectRgbParams::BayerPattern::kRggb, "rggb"},
           {KinectRgbParams::BayerPattern::kGbrg, "gbrg"},
           {KinectRgbParams::BayerPattern::kBggr, "bggr"}}};
}

/// The CFA colour (0 = R, 1 = G, 2 = B) of pixel (u, v) under `pattern`.
int BayerColour(KinectRgbParams::BayerPattern pattern, int u, int v);

/// The model above applied to an 8-bit RGB image (3 channels, checked: InvalidInput otherwise).
/// Deterministic for (rgb, params, seed); pass seed = StreamSeed(experiment, trial, "kinect_rgb_noise").
Result<RgbImage> ApplyKinectRgbNoise(const RgbImage& rgb, const KinectRgbParams& params, uint64_t seed);

}  // namespace perceptbench
