#include "experiments/evaluators/normal_metrics.h"

#include <algorithm>
#include <cmath>

namespace perceptbench {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

bool Defined(const Eigen::Vector3f& n) { return n.allFinite() && n.squaredNorm() > 0.25f; }

}  // namespace

void NormalErrorSums::Add(const NormalErrorSums& o) {
  pixels += o.pixels;
  estimated += o.estimated;
  within += o.within;
  error_deg += o.error_deg;
}

std::vector<NormalPixelClass> ClassifyNormalPixels(const std::vector<Eigen::Vector3f>& truth, int width, int height,
                                                   const NormalClassParams& params) {
  std::vector<NormalPixelClass> out(truth.size(), NormalPixelClass::kNoTruth);
  const float cos_planar = float(std::cos(params.planar_angle_deg / kRadToDeg));
  const int r = params.planar_radius_px;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const size_t i = size_t(v) * width + u;
      if (!Defined(truth[i])) continue;
      if (std::min({u, v, width - 1 - u, height - 1 - v}) < params.border_px) {
        out[i] = NormalPixelClass::kBorder;
        continue;
      }
      bool planar = true;
      for (int dv = -r; dv <= r && planar; ++dv) {
        for (int du = -r; du <= r && planar; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= width || vv >= height) continue;
          const Eigen::Vector3f& n = truth[size_t(vv) * width + uu];
          if (Defined(n) && n.normalized().dot(truth[i].normalized()) < cos_planar) planar = false;
        }
      }
      out[i] = planar ? NormalPixelClass::kPlanar : NormalPixelClass::kEdge;
    }
  }
  return out;
}

std::vector<NormalErrorSums> ScoreNormals(const std::vector<Eigen::Vector3f>& estimate,
                                          const std::vector<Eigen::Vector3f>& truth,
                                          const std::vector<NormalPixelClass>& classes, double within_deg) {
  std::vector<NormalErrorSums> out(4);
  for (size_t i = 0; i < classes.size(); ++i) {
    if (classes[i] == NormalPixelClass::kNoTruth) continue;
    NormalErrorSums& s = out[size_t(classes[i])];
    ++s.pixels;
    if (!Defined(estimate[i])) continue;
    const double c = std::clamp(double(estimate[i].normalized().dot(truth[i].normalized())), -1.0, 1.0);
    const double e = std::acos(c) * kRadToDeg;
    ++s.estimated;
    s.error_deg += e;
    s.within += e <= within_deg ? 1 : 0;
  }
  return out;
}

}  // namespace perceptbench
