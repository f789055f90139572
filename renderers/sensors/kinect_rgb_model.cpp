#include "renderers/sensors/kinect_rgb_model.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"

namespace perceptbench {
namespace {

// Steps 1-3: the sensor samples (full scale), 3 per pixel; a channel the CFA does not sample is NaN.
std::vector<double> Sample(const RgbImage& rgb, const KinectRgbParams& p, uint64_t seed) {
  const double gains[3] = {p.wb_gain_r, p.wb_gain_g, p.wb_gain_b};
  const double inv_well = p.full_well_e > 0 ? 1.0 / p.full_well_e : 0.0;
  const double read = p.full_well_e > 0 ? p.read_noise_e / p.full_well_e : 0.0, read_var = read * read;
  const bool noisy = inv_well > 0;
  Rng rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> s(rgb.data.size(), std::nan(""));
  for (int v = 0; v < rgb.height; ++v) {
    for (int u = 0; u < rgb.width; ++u) {
      const int cfa = BayerColour(p.pattern, u, v);
      for (int c = 0; c < 3; ++c) {
        if (p.demosaic && c != cfa) continue;
        double x = std::min(rgb.at(u, v, c) / 255.0 / gains[c], 1.0);
        if (noisy) x += std::sqrt(std::max(x, 0.0) * inv_well + read_var) * normal(rng);
        s[(size_t(v) * rgb.width + u) * 3 + c] = std::min(x, 1.0);
      }
    }
  }
  return s;
}

// Step 4: bilinear interpolation of the channels the CFA did not sample, in place.
void Demosaic(int width, int height, const KinectRgbParams& p, std::vector<double>* s) {
  const std::vector<double> raw = *s;
  auto at = [&](int u, int v, int c) { return raw[(size_t(v) * width + u) * 3 + c]; };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int cfa = BayerColour(p.pattern, u, v);
      for (int c = 0; c < 3; ++c) {
        if (c == cfa) continue;
        double sum = 0.0;
        int n = 0;
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || uu >= width || vv < 0 || vv >= height || BayerColour(p.pattern, uu, vv) != c) continue;
            sum += at(uu, vv, c);
            ++n;
          }
        }
        (*s)[(size_t(v) * width + u) * 3 + c] = n > 0 ? sum / n : 0.0;
      }
    }
  }
}

}  // namespace

int BayerColour(KinectRgbParams::BayerPattern pattern, int u, int v) {
  // Tiles row-major: {(0,0), (1,0), (0,1), (1,1)}.
  static constexpr int kTiles[4][4] = {{1, 0, 2, 1}, {0, 1, 1, 2}, {1, 2, 0, 1}, {2, 1, 1, 0}};
  return kTiles[int(pattern)][(v & 1) * 2 + (u & 1)];
}

Status KinectRgbParams::Validate() const {
  if (full_well_e != 0) PB_RETURN_IF_ERROR(params::RequireInRange("full_well_e", full_well_e, 10, 1e7));
  PB_RETURN_IF_ERROR(params::RequireInRange("read_noise_e", read_noise_e, 0, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("wb_gain_r", wb_gain_r, 0.25, 8));
  PB_RETURN_IF_ERROR(params::RequireInRange("wb_gain_g", wb_gain_g, 0.25, 8));
  return params::RequireInRange("wb_gain_b", wb_gain_b, 0.25, 8);
}

Result<RgbImage> ApplyKinectRgbNoise(const RgbImage& rgb, const KinectRgbParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate().WithContext("kinect rgb noise"));
  if (rgb.channels != 3 || rgb.empty() || rgb.data.size() != size_t(rgb.width) * rgb.height * 3) {
    return InvalidInput("kinect rgb noise: expected a non-empty 3-channel RGB image");
  }
  std::vector<double> s = Sample(rgb, params, seed);
  if (params.demosaic) Demosaic(rgb.width, rgb.height, params, &s);
  const double gains[3] = {params.wb_gain_r, params.wb_gain_g, params.wb_gain_b};
  RgbImage out(rgb.width, rgb.height, 3);
  for (size_t i = 0; i < out.data.size(); ++i) {
    out.data[i] = uint8_t(std::lround(255.0 * std::clamp(gains[i % 3] * s[i], 0.0, 1.0)));
  }
  return out;
}

}  // namespace perceptbench
