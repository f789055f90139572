#include "renderers/sensors/fast_normal.h"

#include "datasets/core/rng.h"

namespace perceptbench {
namespace {

// ZIGNOR's constants for 128 layers: R, the base layer's right edge, and V, each layer's area.
constexpr double kZigR = 3.442619855899;
constexpr double kZigV = 9.91256303526217e-3;

struct ZigguratTables {
  double x[FastNormalRng::kLayers + 1];
  double ratio[FastNormalRng::kLayers];
  ZigguratTables() {
    double f = std::exp(-0.5 * kZigR * kZigR);
    x[0] = kZigV / f;
    x[1] = kZigR;
    x[FastNormalRng::kLayers] = 0.0;
    for (int i = 2; i < FastNormalRng::kLayers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kZigV / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    for (int i = 0; i < FastNormalRng::kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

const ZigguratTables& Tables() {
  static const ZigguratTables tables;
  return tables;
}

}  // namespace

FastNormalRng::FastNormalRng(uint64_t seed) : x_(Tables().x), ratio_(Tables().ratio) {
  for (int i = 0; i < 4; ++i) s_[i] = SplitMix64(seed + static_cast<uint64_t>(i) * 0x9e3779b97f4a7c15ull);
}

double FastNormalRng::NormalSlow(int layer, double u) {
  for (;;) {
    if (layer == 0) {
      // The tail beyond R (Marsaglia 1964): exponential proposals, accepted under the normal density.
      double x, y;
      do {
        x = std::log(Uniform01()) / kZigR;
        y = std::log(Uniform01());
      } while (-2.0 * y < x * x);
      return u < 0.0 ? x - kZigR : kZigR - x;
    }
    // The wedge between the layer's rectangle and the density: accept under exp(-x^2 / 2).
    const double x = u * x_[layer];
    const double f0 = std::exp(-0.5 * (x_[layer] * x_[layer] - x * x));
    const double f1 = std::exp(-0.5 * (x_[layer + 1] * x_[layer + 1] - x * x));
    if (f1 + Uniform01() * (f0 - f1) < 1.0) return x;
    // Rejected: a fresh draw, as Normal() would make it.
    const uint64_t bits = NextU64();
    layer = static_cast<int>(bits & 0x7F);
    u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;
    if (std::abs(u) < ratio_[layer]) return u * x_[layer];
  }
}

}  // namespace perceptbench
