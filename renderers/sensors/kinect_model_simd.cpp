#include "renderers/sensors/kinect_model_simd.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "datasets/core/rng.h"

namespace perceptbench::kinect_simd {
namespace {

constexpr float kPiF = 3.14159265358979f;
constexpr float kHalfPiF = 1.57079632679490f;
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

// The passes are written once, as always-inlined bodies, and compiled three times: in a wrapper for
// the x86-64 baseline, one with target("avx2") and one with AVX-512 (F, BW, DQ, VL; GCC still prefers
// 256-bit vectors there, but has the mask registers and more instructions); GCC inlines baseline code
// into such functions.
#define PB_LANES_BODY inline __attribute__((always_inline))
#define PB_LANES_AVX2 __attribute__((target("avx2")))
#define PB_LANES_AVX512 __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl")))

inline uint32_t Rotl32(uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

// One xoshiro128++ step (Blackman & Vigna): the output, and the state advanced.
inline uint32_t Xoshiro128pp(uint32_t& s0, uint32_t& s1, uint32_t& s2, uint32_t& s3) {
  const uint32_t result = Rotl32(s0 + s3, 7) + s0;
  const uint32_t t = s1 << 9;
  s2 ^= s0;
  s3 ^= s1;
  s1 ^= s2;
  s0 ^= s3;
  s2 ^= t;
  s3 = Rotl32(s3, 11);
  return result;
}

inline float BitsToFloat(int32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}
inline int32_t FloatToBits(float f) {
  int32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

// ln(x) for normal x > 0: x = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s), s = (m - 1) / (m + 1),
// |s| <= 0.172, the series to s^9 (truncation < 1e-9).
inline float LogPositive(float x) {
  const int32_t bits = FloatToBits(x);
  int32_t e = ((bits >> 23) & 0xFF) - 127;
  float m = BitsToFloat((bits & 0x7FFFFF) | 0x3F800000);  // [1, 2)
  const int32_t big = m > 1.41421356f;
  m = big ? 0.5f * m : m;
  e += big;
  const float s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
  const float series = 1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9))));
  return float(e) * 0.693147180559945f + 2.0f * s * series;
}

// Largest integer <= x, for |x| < 2^31 (exact: the AVX2 clones round with roundps, the SSE2 ones inline
// a truncate-and-correct sequence, as -fno-trapping-math allows).
inline int FloorToInt(float x) { return static_cast<int>(std::floor(x)); }

inline bool Connected(float a, float b, float rel) { return std::abs(a - b) <= rel * std::min(a, b); }

// acos(c) for c in [0, 1] (kinect_model_fast.h's polynomial, in float).
inline float AcosPolynomialF(float c) {
  const float p =
      1.5707963050f +
      c * (-0.2145988016f +
           c * (0.0889789874f +
                c * (-0.0501743046f + c * (0.0308918810f + c * (-0.0170881256f + c * (0.0066700901f - 0.0012624911f * c))))));
  return std::sqrt(1.0f - c) * p;
}

// Buffers of the stages, one set per thread, kept from frame to frame: after a sequence's first frame
// (its frames have one size) the stages allocate nothing. Every buffer a stage reads is written (or
// filled) for the frame before it is read.
struct Workspace {
  // projector shadow, one row
  std::vector<float> iz, xp, slope, front;
  std::vector<int> cell, c0, c1;
  // dropouts and incidence
  std::vector<uint8_t> ok, quad;
  std::vector<float> rxp, ry, zrows, zero, ratio, cosine;
  // noise, one row
  std::vector<float> jitter, axial_draws, zrow, arow, fu, fv;
  std::vector<int> srow, nidx, qidx;
  std::vector<uint16_t> mrow;
};

Workspace& ThreadWorkspace() {
  thread_local Workspace w;
  return w;
}

// Adds (ORs) into shadow[v * W + u] the pixels whose surface point a projector at offset_x (camera
// +x, metres) cannot see: kinect_fast::AddShadow's per-row z-buffer of inverse depth (2 cells per
// projector pixel, every connected neighbour pair a segment) in float, the per-pixel passes
// branch-free, the z-buffer fill with the first three cells of a segment unrolled.
PB_LANES_BODY void AddShadowFloat(const float* dz, int W, int H, float fx, float offset_x, float tolerance,
                                    float rel, Workspace& w, uint8_t* shadow) {
  constexpr float kSuper = 2.0f;
  constexpr int kUnrolled = 3;  // segment cells written without a loop (a pixel's segment spans ~2)
  constexpr int kSinks = 32;    // cells after the z-buffer's that take the writes outside a segment, in
                                // turn, so that no chain of dependent writes runs through one of them
  const float shift = fx * offset_x;  // projector column = u - shift / z
  const float limit = 1.0f + tolerance;
  w.iz.resize(W);
  w.xp.resize(W);
  w.slope.resize(W);
  w.cell.resize(W);
  w.c0.resize(W);
  w.c1.resize(W);
  float* iz = w.iz.data();
  float* xp = w.xp.data();
  float* slope = w.slope.data();
  int* cell = w.cell.data();
  int* c0 = w.c0.data();
  int* c1 = w.c1.data();
  for (int v = 0; v < H; ++v) {
    const float* row = dz + size_t(v) * W;
    float lo = 3.0e38f, hi = -3.0e38f;
    for (int u = 0; u < W; ++u) {
      const float z = row[u];
      iz[u] = z > 0.0f ? 1.0f / std::max(z, 1e-30f) : 0.0f;
      xp[u] = float(u) - shift * iz[u];
    }
    for (int u = 0; u < W; ++u) {
      const bool valid = row[u] > 0.0f;
      lo = std::min(lo, valid ? xp[u] : 3.0e38f);
      hi = std::max(hi, valid ? xp[u] : -3.0e38f);
    }
    if (!(lo <= hi)) continue;
    const float origin = float(FloorToInt(lo)) - 1.0f;
    const int n = -FloorToInt(-(hi - origin) * kSuper) + 2;  // ceil, + 2: a valid pixel's cells are in [0, n)
    w.front.assign(size_t(n) + kSinks, 0.0f);  // cells n.. are sinks: no pixel with a return reads them
    float* front = w.front.data();
    // Per pixel (vectorised): its nearest cell (a sink if it has no return), and the segment to its
    // right neighbour when the two are on one surface: cells c0[u]..c1[u] (c1 < c0: none), inverse
    // depth iz[u] + (x - xp[u]) slope[u].
    for (int u = 0; u < W; ++u) {
      const int c = FloorToInt((xp[u] - origin) * kSuper + 0.5f);
      cell[u] = row[u] > 0.0f ? c : n + (u & (kSinks - 1));
    }
    for (int u = 0; u + 1 < W; ++u) {
      const float z0 = row[u], z1 = row[u + 1], x0 = xp[u], x1 = xp[u + 1];
      const float xa = std::min(x0, x1), xb = std::max(x0, x1);
      const int segment = (z0 > 0.0f) & (z1 > 0.0f) & Connected(z0, z1, rel) & (xb - xa >= 1e-6f);
      const float dx = x1 - x0;
      slope[u] = (iz[u + 1] - iz[u]) / (segment ? dx : 1.0f);
      const int first = -FloorToInt(-(xa - origin) * kSuper);  // ceil
      const int last = FloorToInt((xb - origin) * kSuper);
      c0[u] = segment ? first : 0;
      c1[u] = segment ? last : -1;
    }
    c0[W - 1] = 0;  // the last pixel has no right neighbour
    c1[W - 1] = -1;
    for (int u = 0; u < W; ++u) {
      front[cell[u]] = std::max(front[cell[u]], iz[u]);  // iz = 0 without a return
      const float x0 = xp[u], izu = iz[u], k = slope[u];
      const int a = c0[u], b = c1[u];
      for (int j = 0; j < kUnrolled; ++j) {
        const int c = a + j;
        const float x = origin + float(c) * (1.0f / kSuper);
        const int at = c <= b ? c : n + ((kUnrolled * u + j) & (kSinks - 1));
        front[at] = std::max(front[at], izu + (x - x0) * k);
      }
      for (int c = a + kUnrolled; c <= b; ++c) {
        const float x = origin + float(c) * (1.0f / kSuper);
        front[c] = std::max(front[c], izu + (x - x0) * k);
      }
    }
    uint8_t* srow = shadow + size_t(v) * W;
    for (int u = 0; u < W; ++u) {
      const float z = row[u];
      srow[u] |= (z > 0.0f) & (z * front[cell[u]] > limit);
    }
  }
}
// LaneNormals::Fill's draws, from and into the lanes' state s[4][kLanes].
PB_LANES_BODY void FillBody(uint32_t (*s)[LaneNormals::kLanes], float* out, size_t n) {
  constexpr int kLanes = LaneNormals::kLanes, kBlock = LaneNormals::kBlock;
  for (size_t k = 0; k < n; k += kBlock) {
    float* o = out + k;
    for (int l = 0; l < kLanes; ++l) {  // two xoshiro128++ steps in every lane, then Box-Muller
      uint32_t s0 = s[0][l], s1 = s[1][l], s2 = s[2][l], s3 = s[3][l];
      const uint32_t r1 = Xoshiro128pp(s0, s1, s2, s3);
      const uint32_t r2 = Xoshiro128pp(s0, s1, s2, s3);
      s[0][l] = s0;
      s[1][l] = s1;
      s[2][l] = s2;
      s[3][l] = s3;
      // u1 in (0, 1) and the half angle phi = pi (u2 - 1/2) in [-pi/2, pi/2), 24 bits each.
      const float u1 = (float(int32_t(r1 >> 8)) + 0.5f) * 0x1.0p-24f;
      const float phi = (float(int32_t(r2 >> 8)) * 0x1.0p-24f - 0.5f) * kPiF;
      const float radius = std::sqrt(-2.0f * LogPositive(u1));
      const float p2 = phi * phi;  // sin and cos of phi by their Taylor series (truncation < 4e-8)
      const float sn = phi * (1.0f + p2 * (-1.0f / 6 + p2 * (1.0f / 120 + p2 * (-1.0f / 5040 +
                                   p2 * (1.0f / 362880 - p2 * (1.0f / 39916800))))));
      const float cs = 1.0f + p2 * (-0.5f + p2 * (1.0f / 24 + p2 * (-1.0f / 720 + p2 * (1.0f / 40320 +
                                   p2 * (-1.0f / 3628800 + p2 * (1.0f / 479001600))))));
      o[l] = radius * (1.0f - 2.0f * sn * sn);  // cos(2 phi): the angle uniform over [-pi, pi)
      o[kLanes + l] = radius * (2.0f * sn * cs);  // sin(2 phi)
    }
  }
}

PB_LANES_AVX2 void FillAvx2(uint32_t (*s)[LaneNormals::kLanes], float* out, size_t n) { FillBody(s, out, n); }
PB_LANES_AVX512 void FillAvx512(uint32_t (*s)[LaneNormals::kLanes], float* out, size_t n) { FillBody(s, out, n); }
void FillBaseline(uint32_t (*s)[LaneNormals::kLanes], float* out, size_t n) { FillBody(s, out, n); }

}  // namespace

Isa BestIsa() {
  static const Isa best = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                                  __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl")
                              ? Isa::kAvx512
                          : __builtin_cpu_supports("avx2") ? Isa::kAvx2
                                                           : Isa::kBaseline;
  return best;
}

LaneNormals::LaneNormals(uint64_t seed) {
  for (int l = 0; l < kLanes; ++l) {
    const uint64_t a = SplitMix64(seed + uint64_t(2 * l) * 0x9e3779b97f4a7c15ull);
    const uint64_t b = SplitMix64(seed + uint64_t(2 * l + 1) * 0x9e3779b97f4a7c15ull);
    s_[0][l] = uint32_t(a);
    s_[1][l] = uint32_t(a >> 32);
    s_[2][l] = uint32_t(b);
    s_[3][l] = uint32_t(b >> 32);
    if ((s_[0][l] | s_[1][l] | s_[2][l] | s_[3][l]) == 0) s_[0][l] = 1;  // xoshiro's one forbidden state
  }
}

void LaneNormals::Fill(float* out, size_t n, Isa isa) {
  switch (isa) {
    case Isa::kAvx512: return FillAvx512(s_, out, n);
    case Isa::kAvx2: return FillAvx2(s_, out, n);
    case Isa::kBaseline: return FillBaseline(s_, out, n);
  }
}

namespace {

PB_LANES_BODY void StagesBody(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                              RenderedView* out, Isa isa) {
  const CameraIntrinsics& K = clean.intrinsics;
  const int W = clean.depth.width, H = clean.depth.height;
  const size_t N = size_t(W) * H;
  const float* dz = clean.depth.data.data();
  const bool have_normals = clean.normals.width == W && clean.normals.height == H && clean.normals.channels == 3;
  const float* nrm = have_normals ? clean.normals.data.data() : nullptr;
  const float rel = float(params.tear_relative_jump);
  Workspace& w = ThreadWorkspace();

  // 1. Dropouts: projector shadow (and IR-camera occlusion with registered_to_rgb), range, incidence.
  std::vector<uint8_t>& ok = w.ok;  // first 1 = shadowed, then 1 = a return survives the dropouts
  ok.assign(N, 0);
  const double ir_x = params.registered_to_rgb ? params.rgb_to_ir_offset_x_m : 0.0;
  const float tolerance = float(params.shadow_depth_tolerance);
  if (params.projector_shadow) {
    AddShadowFloat(dz, W, H, float(K.fx), float(ir_x + params.projector_offset_x_m), tolerance, rel, w,
                   ok.data());
  }
  if (params.registered_to_rgb) AddShadowFloat(dz, W, H, float(K.fx), float(ir_x), tolerance, rel, w, ok.data());
  // Padded rows (index u + 1 is pixel u; 0 outside the image): rays rx, and the depths of rows v - 1, v, v + 1.
  std::vector<float>&rxp = w.rxp, &ry = w.ry, &zrows = w.zrows, &zero = w.zero;
  rxp.assign(W + 2, 0.0f);
  ry.resize(H);
  zrows.assign(3 * size_t(W + 2), 0.0f);
  zero.assign(W + 2, 0.0f);
  for (int u = 0; u < W; ++u) rxp[u + 1] = float((u - K.cx) / K.fx);
  for (int v = 0; v < H; ++v) ry[v] = float((v - K.cy) / K.fy);
  const float cos_cutoff = params.incidence_cutoff && params.max_incidence_deg < 90.0
                               ? float(std::cos(params.max_incidence_deg * kRadPerDeg))
                               : -1.0f;
  const float theta_clamp = float(params.max_theta_for_noise_deg * kRadPerDeg);
  const float min_z = params.range_cutoff ? float(params.min_range_m) : 0.0f;
  const float max_z = params.range_cutoff ? float(params.max_range_m) : 3.0e38f;
  std::vector<float>& ratio = w.ratio;  // theta / (pi/2 - theta) of the noise's (clamped) theta; 0 without one
  std::vector<float>& cosine = w.cosine;  // of one row; < 0 = no incidence angle
  ratio.resize(N);  // every pixel written below
  cosine.resize(W);
  auto padded = [&](int v) -> const float* {
    if (v < 0 || v >= H) return zero.data();
    float* r = zrows.data() + size_t(v % 3) * (W + 2);
    return r;
  };
  auto load_row = [&](int v) {
    float* r = zrows.data() + size_t(v % 3) * (W + 2);
    std::copy(dz + size_t(v) * W, dz + size_t(v + 1) * W, r + 1);
  };
  if (H > 0) load_row(0);
  for (int v = 0; v < H; ++v) {
    if (v + 1 < H) load_row(v + 1);
    const float* zm = padded(v - 1) + 1;  // zm[u]: pixel (u, v - 1); zm[-1] and zm[W] are 0
    const float* zc = padded(v) + 1;
    const float* zp = padded(v + 1) + 1;
    const float* rx = rxp.data() + 1;
    const float yv = ry[v], ym = v > 0 ? ry[v - 1] : 0.0f, yp = v + 1 < H ? ry[v + 1] : 0.0f;
    if (have_normals) {
      for (int u = 0; u < W; ++u) {
        const float* n = nrm + 3 * (size_t(v) * W + u);
        const float nx = n[0], ny = n[1], nz = n[2];
        const float nn = nx * nx + ny * ny + nz * nz;
        const float rr = rx[u] * rx[u] + yv * yv + 1.0f;
        const float cn = std::abs(nx * rx[u] + ny * yv + nz) / std::sqrt(std::max(nn * rr, 1e-30f));
        cosine[u] = nn < 1e-12f ? -2.0f : std::min(1.0f, cn);
      }
    } else {
      std::fill(cosine.begin(), cosine.end(), -2.0f);  // -2 = no rendered normal
    }
    int missing = !have_normals;  // any pixel of the row without a rendered normal
    for (int u = 0; u < W; ++u) missing |= cosine[u] == -2.0f;
    // Without a rendered normal: tangents from neighbours on the same surface (central difference,
    // else one-sided), their cross product the normal; branch-free (selects) so the loop vectorises.
    if (missing) {
      for (int u = 0; u < W; ++u) {
        const float z = zc[u];
        const float zl = zc[u - 1], zr = zc[u + 1], zu = zm[u], zd = zp[u];
        const bool okl = (zl > 0.0f) & Connected(zl, z, rel), okr = (zr > 0.0f) & Connected(zr, z, rel);
        const bool oku = (zu > 0.0f) & Connected(zu, z, rel), okd = (zd > 0.0f) & Connected(zd, z, rel);
        const float xl = rx[u - 1], xc = rx[u], xr = rx[u + 1];  // loaded unconditionally, then selected
        const float za = okl ? zl : z, zb = okr ? zr : z, xa = okl ? xl : xc, xb = okr ? xr : xc;
        const float tux = zb * xb - za * xa, tuy = (zb - za) * yv, tuz = zb - za;
        const float zva = oku ? zu : z, zvb = okd ? zd : z, ya = oku ? ym : yv, yb = okd ? yp : yv;
        const float tvx = (zvb - zva) * rx[u], tvy = zvb * yb - zva * ya, tvz = zvb - zva;
        const float nx = tuy * tvz - tuz * tvy, ny = tuz * tvx - tux * tvz, nz = tux * tvy - tuy * tvx;
        const float nn = nx * nx + ny * ny + nz * nz;
        const float rr = rx[u] * rx[u] + yv * yv + 1.0f;
        const float cn = std::min(1.0f, std::abs(nx * rx[u] + ny * yv + nz) / std::sqrt(std::max(nn * rr, 1e-37f)));
        const bool formed = (okl | okr) & (oku | okd) & (nn >= 1e-30f);
        const float from_depth = formed ? cn : -1.0f;
        const float c = cosine[u];
        cosine[u] = z > 0.0f ? (c == -2.0f ? from_depth : c) : -1.0f;
      }
    } else {
      for (int u = 0; u < W; ++u) cosine[u] = zc[u] > 0.0f ? cosine[u] : -1.0f;
    }
    // The noise's theta ratio (dropped returns too: the lateral jitter at a pixel uses its own theta)
    // and the dropouts.
    float* rrow = ratio.data() + size_t(v) * W;
    uint8_t* orow = ok.data() + size_t(v) * W;
    for (int u = 0; u < W; ++u) {
      const float c = cosine[u];
      const float theta = std::min(AcosPolynomialF(std::max(c, 0.0f)), theta_clamp);
      rrow[u] = c >= 0.0f ? theta / (kHalfPiF - theta) : 0.0f;
    }
    const float* crow = cosine.data();
    for (int u = 0; u < W; ++u) {  // orow is 1 where shadowed
      const float c = crow[u], z = zc[u];
      const bool keep = (z > 0.0f) & (z >= min_z) & (z <= max_z) & ((c < 0.0f) | (c >= cos_cutoff));
      orow[u] = keep & (orow[u] == 0);
    }
  }

  // Bilinear cells: quad[v * W + u] = 1 if pixels (u..u+1, v..v+1) are all valid and pairwise on one surface.
  std::vector<uint8_t>& quad = w.quad;
  quad.assign(N, 0);
  for (int v = 0; v + 1 < H; ++v) {
    const float* a = dz + size_t(v) * W;
    const float* b = a + W;
    const uint8_t* oa = ok.data() + size_t(v) * W;
    const uint8_t* ob = oa + W;
    uint8_t* q = quad.data() + size_t(v) * W;
    for (int u = 0; u + 1 < W; ++u) {
      const float z00 = a[u], z10 = a[u + 1], z01 = b[u], z11 = b[u + 1];
      const bool all = (oa[u] & oa[u + 1] & ob[u] & ob[u + 1]) != 0;  // ok is 0 or 1
      const bool one = Connected(z00, z10, rel) & Connected(z00, z01, rel) & Connected(z00, z11, rel) &
                       Connected(z10, z01, rel) & Connected(z10, z11, rel) & Connected(z01, z11, rel);
      q[u] = all & one;
    }
  }

  // 2. Lateral noise, 3. axial noise, 4. disparity quantisation, then mask and normals from the
  //    source pixel, row by row.
  LaneNormals lateral(StreamSeed(seed, "", "kinect_lateral")), axial(StreamSeed(seed, "", "kinect_axial"));
  const float lateral_scale = float(K.fx / params.lateral_reference_fx_px);
  const float fb = float(params.disparity_focal_px * params.baseline_m);
  const float sub = float(params.disparity_subpixel), fb_sub = fb * sub;  // z = f b / d, d = steps / sub
  float* oz = out->depth.data.data();
  const bool has_mask = !clean.mask.empty();
  const size_t mc = has_mask ? clean.mask.channels : 0;
  if (have_normals) out->normals = NormalImage(W, H, 3);
  std::vector<float>&jitter = w.jitter, &axial_draws = w.axial_draws;
  jitter.resize(LaneNormals::RoundUp(2 * size_t(W)));
  axial_draws.assign(LaneNormals::RoundUp(W), 0.0f);  // stays 0 without axial noise
  std::vector<float>&zrow = w.zrow, &arow = w.arow, &fu = w.fu, &fv = w.fv;
  std::vector<int>&srow = w.srow, &nidx = w.nidx, &qidx = w.qidx;
  std::vector<uint16_t>& mrow = w.mrow;  // the mask value of the source pixel
  for (auto* b : {&zrow, &arow, &fu, &fv}) b->resize(W);
  for (auto* b : {&srow, &nidx, &qidx}) b->resize(W);
  mrow.resize(W);
  const uint16_t* mask_in = has_mask ? clean.mask.data.data() : nullptr;
  for (int v = 0; v < H; ++v) {
    const size_t row0 = size_t(v) * W;
    if (params.lateral_noise) {
      lateral.Fill(jitter.data(), 2 * size_t(W), isa);
      const float* rrow = ratio.data() + row0;
      // The jittered positions' nearest pixel (nidx) and bilinear cell (qidx), -1 = none, and the
      // cell's fractions (fu, fv): one vectorised pass; then the lookups.
      for (int u = 0; u < W; ++u) {
        const float sigma_l = lateral_scale * (0.8f + 0.035f * rrow[u]);
        const float su = float(u) + sigma_l * jitter[2 * size_t(u)];
        const float sv = float(v) + sigma_l * jitter[2 * size_t(u) + 1];
        const int u0 = FloorToInt(su), v0 = FloorToInt(sv);
        const float fa = su - float(u0), fbv = sv - float(v0);
        const int nu = u0 + (fa >= 0.5f ? 1 : 0), nv = v0 + (fbv >= 0.5f ? 1 : 0);
        const bool inside = (nu >= 0) & (nu < W) & (nv >= 0) & (nv < H);
        nidx[u] = inside ? nv * W + nu : -1;
        qidx[u] = inside & (u0 >= 0) & (v0 >= 0) ? v0 * W + u0 : -1;  // quad is 0 on the last row and column
        fu[u] = fa;
        fv[u] = fbv;
      }
      for (int u = 0; u < W; ++u) {
        const int ni = nidx[u];
        int src = -1;
        float z = 0.0f, a = 0.0f;
        uint16_t m = 0;
        if (ni >= 0 && ok[size_t(ni)]) {
          src = ni;
          z = dz[size_t(ni)];
          a = ratio[size_t(ni)];
          m = has_mask ? mask_in[size_t(ni) * mc] : 0;
          const int qi = qidx[u];
          if (qi >= 0 && quad[size_t(qi)]) {
            const size_t i00 = size_t(qi);
            const float top = dz[i00] + fu[u] * (dz[i00 + 1] - dz[i00]);
            const float bottom = dz[i00 + W] + fu[u] * (dz[i00 + W + 1] - dz[i00 + W]);
            z = top + fv[u] * (bottom - top);
          }
        }
        srow[u] = src;
        zrow[u] = z;
        arow[u] = a;
        mrow[u] = m;
      }
    } else {
      for (int u = 0; u < W; ++u) {
        const size_t i = row0 + u;
        srow[u] = ok[i] ? int(i) : -1;
        zrow[u] = ok[i] ? dz[i] : 0.0f;
        arow[u] = ok[i] ? ratio[i] : 0.0f;
        mrow[u] = ok[i] && has_mask ? mask_in[i * mc] : 0;
      }
    }
    if (params.axial_noise) axial.Fill(axial_draws.data(), size_t(W), isa);  // else the draws stay 0
    float* orow = oz + row0;
    const float* zin = zrow.data();
    const float* ain = arow.data();
    const float* draw = axial_draws.data();
    const int* sources = srow.data();
    for (int u = 0; u < W; ++u) {  // branch-free (selects), so the loops vectorise
      const float z = zin[u], a = ain[u];
      const float zs = std::max(z, 1e-3f);
      const float zn = z + (0.0012f + 0.0019f * (zs - 0.4f) * (zs - 0.4f) + 0.0001f * a * a / std::sqrt(zs)) *
                               draw[u];
      orow[u] = (sources[u] >= 0) & (z > 0.0f) & (zn > 0.0f) ? zn : 0.0f;
    }
    if (params.quantize_disparity) {
      for (int u = 0; u < W; ++u) {
        const float zn = orow[u];
        const float steps = float(FloorToInt(fb_sub / std::max(zn, 1e-6f) + 0.5f));  // round(f b sub / z)
        orow[u] = (zn > 0.0f) & (steps > 0.0f) ? fb_sub / std::max(steps, 1.0f) : 0.0f;
      }
    }
    if (has_mask && mc == 1) {  // vectorised
      uint16_t* omask = out->mask.data.data() + row0;
      for (int u = 0; u < W; ++u) omask[u] = uint16_t(mrow[u] * uint16_t(orow[u] > 0.0f));
    } else if (has_mask) {
      for (int u = 0; u < W; ++u) out->mask.data[(row0 + u) * mc] = orow[u] > 0.0f ? mrow[u] : 0;
    }
    if (have_normals) {
      float* on = out->normals.data.data() + 3 * row0;
      for (int u = 0; u < W; ++u) {
        if (!(orow[u] > 0.0f)) continue;
        const float* n = nrm + size_t(srow[u]) * 3;
        on[3 * u] = n[0];
        on[3 * u + 1] = n[1];
        on[3 * u + 2] = n[2];
      }
    }
  }
}

PB_LANES_AVX2 void StagesAvx2(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                              RenderedView* out) {
  StagesBody(clean, params, seed, out, Isa::kAvx2);
}
PB_LANES_AVX512 void StagesAvx512(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                                  RenderedView* out) {
  StagesBody(clean, params, seed, out, Isa::kAvx512);
}
void StagesBaseline(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed, RenderedView* out) {
  StagesBody(clean, params, seed, out, Isa::kBaseline);
}

}  // namespace

void StructuredLightStages(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                           RenderedView* out, Isa isa) {
  switch (isa) {
    case Isa::kAvx512: return StagesAvx512(clean, params, seed, out);
    case Isa::kAvx2: return StagesAvx2(clean, params, seed, out);
    case Isa::kBaseline: return StagesBaseline(clean, params, seed, out);
  }
}

}  // namespace perceptbench::kinect_simd
