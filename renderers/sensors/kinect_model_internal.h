// Helpers shared by the Kinect model's reference stages (kinect_model.cpp) and its fast-engine
// stages (kinect_model_fast.cpp); not part of the model's interface.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace perceptbench::kinect_internal {

// True if neighbouring depths za, zb (both > 0) lie on one surface (no tear between them).
inline bool Connected(float za, float zb, double rel_jump) {
  return std::abs(za - zb) <= rel_jump * std::min(za, zb);
}

// static_cast<int>(std::lround(x)) and static_cast<int>(std::floor(x)) without libm calls where
// |x| < 2^30: t = trunc(x), and the fraction x - t is exact, so both are bit for bit the library's
// (halves round away from zero).
struct Rounded {
  int nearest, floor;
};
inline Rounded RoundAndFloor(double x) {
  if (!(std::abs(x) < 0x1.0p30)) return {static_cast<int>(std::lround(x)), static_cast<int>(std::floor(x))};
  const int t = static_cast<int>(x);
  const double f = x - t;
  return {t + (f >= 0.5) - (f <= -0.5), t - (f < 0.0)};
}

// std::round of x >= 0 (any magnitude; the fraction is exact below 2^52, above it x is an integer).
inline double RoundNonNegative(double x) {
  if (!(x < 0x1.0p52)) return x;
  const int64_t t = static_cast<int64_t>(x);
  return static_cast<double>(t + (x - static_cast<double>(t) >= 0.5));
}

// The depth at a jittered position: the nearest valid source pixel's, bilinear when the four
// neighbours are valid and on one surface (no mixing across edges); -1 = no return there. dz: depth,
// ok: 1 = a valid return, both row-major W x H.
inline int Resample(const float* dz, const uint8_t* ok, int W, int H, double su, double sv, double rel_jump,
                    float* z_out) {
  const Rounded ru = RoundAndFloor(su), rv = RoundAndFloor(sv);  // std::lround and std::floor
  const int nu = ru.nearest, nv = rv.nearest;
  if (!(nu >= 0 && nu < W && nv >= 0 && nv < H && ok[size_t(nv) * W + nu])) return -1;
  *z_out = dz[size_t(nv) * W + nu];
  const int u0 = ru.floor, v0 = rv.floor;
  const size_t i00 = size_t(v0) * W + u0;
  if (u0 >= 0 && v0 >= 0 && u0 + 1 < W && v0 + 1 < H && ok[i00] && ok[i00 + 1] && ok[i00 + W] &&
      ok[i00 + W + 1]) {
    const float z00 = dz[i00], z10 = dz[i00 + 1], z01 = dz[i00 + W], z11 = dz[i00 + W + 1];
    const double r = rel_jump;
    if (Connected(z00, z10, r) && Connected(z00, z01, r) && Connected(z00, z11, r) && Connected(z10, z01, r) &&
        Connected(z10, z11, r) && Connected(z01, z11, r)) {
      const double a = su - u0, b = sv - v0;
      *z_out = static_cast<float>((1 - a) * (1 - b) * z00 + a * (1 - b) * z10 + (1 - a) * b * z01 + a * b * z11);
    }
  }
  return nv * W + nu;
}

}  // namespace perceptbench::kinect_internal
