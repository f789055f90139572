// A fast engine for standard normal draws: xoshiro256++ (Blackman & Vigna, "Scrambled linear
// pseudorandom number generators", ACM TOMS 2021) seeded through splitmix64, and the 128-layer
// ziggurat of Marsaglia & Tsang (J. Stat. Softw. 2000) in Doornik's form (ZIGNOR, "An improved
// ziggurat method to generate normal random samples", 2005): one 64-bit draw per sample in ~99% of
// the cases (the layer index from its low 7 bits, the abscissa from its top 53 bits).
// Deterministic for a seed with one libm (the engine is integer arithmetic; the tables and the rare
// slow path use std::exp / std::log / std::sqrt), as std::normal_distribution is with one libstdc++
// (datasets/core/rng.h); the draws differ from std::normal_distribution over std::mt19937_64.
#pragma once

#include <cmath>
#include <cstdint>

namespace perceptbench {

class FastNormalRng {
 public:
  explicit FastNormalRng(uint64_t seed);

  /// Next 64 uniform bits (xoshiro256++).
  uint64_t NextU64() {
    const uint64_t result = Rotl(s_[0] + s_[3], 23) + s_[0];
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Uniform in the open interval (0, 1), 53-bit resolution.
  double Uniform01() { return (static_cast<double>(NextU64() >> 11) + 0.5) * 0x1.0p-53; }

  /// A standard normal draw N(0, 1).
  double Normal() {
    const uint64_t bits = NextU64();
    const int layer = static_cast<int>(bits & 0x7F);
    const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;  // [-1, 1)
    if (std::abs(u) < ratio_[layer]) return u * x_[layer];  // inside the layer's rectangle
    return NormalSlow(layer, u);
  }

  static constexpr int kLayers = 128;

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  double NormalSlow(int layer, double u);  // the base layer's tail and the wedges

  uint64_t s_[4];
  const double* x_;      // layer edges x_[0] > x_[1] > ... > x_[kLayers] = 0 (x_[0]: the base strip's V / f(R))
  const double* ratio_;  // x_[i + 1] / x_[i]
};

}  // namespace perceptbench
