#include "renderers/sensors/kinect_model_fast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "datasets/core/rng.h"
#include "renderers/sensors/fast_normal.h"
#include "renderers/sensors/kinect_model_internal.h"

namespace perceptbench::kinect_fast {
namespace {

using kinect_internal::Connected;
using kinect_internal::Resample;
using kinect_internal::RoundAndFloor;
using kinect_internal::RoundNonNegative;

constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kRadPerDeg = kHalfPi / 90.0;

// Adds (ORs) into shadow[v * W + u] the pixels whose surface point a projector at offset_x (camera
// +x, metres) cannot see: the reference's per-row z-buffer of the depth seen from the projector
// (kSuper cells per projector pixel, every connected neighbour pair a segment) held as inverse depth.
void AddShadow(const float* dz, int W, int H, double fx, double offset_x, const KinectNoiseParams& p,
               uint8_t* shadow) {
  constexpr int kSuper = 2;
  const double shift = fx * offset_x;  // projector column = u - shift / z
  const double limit = 1.0 + p.shadow_depth_tolerance;
  std::vector<double> iz(W), xp(W);
  std::vector<double> front;  // per cell: the largest inverse depth the projector sees there
  for (int v = 0; v < H; ++v) {
    const float* row = dz + size_t(v) * W;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int u = 0; u < W; ++u) {
      if (!(row[u] > 0.0f)) continue;
      iz[u] = 1.0 / row[u];
      xp[u] = u - shift * iz[u];
      lo = std::min(lo, xp[u]);
      hi = std::max(hi, xp[u]);
    }
    if (!(lo <= hi)) continue;
    const double origin = std::floor(lo) - 1.0;
    const int n = static_cast<int>(std::ceil((hi - origin) * kSuper)) + 2;
    front.assign(n, 0.0);
    auto cell_of = [&](double x) { return RoundAndFloor((x - origin) * kSuper).nearest; };
    for (int u = 0; u < W; ++u) {
      if (!(row[u] > 0.0f)) continue;
      double& own = front[cell_of(xp[u])];
      own = std::max(own, iz[u]);
      if (u + 1 >= W || !(row[u + 1] > 0.0f) || !Connected(row[u], row[u + 1], p.tear_relative_jump)) continue;
      const double x0 = xp[u], x1 = xp[u + 1];
      const double xa = std::min(x0, x1), xb = std::max(x0, x1);
      if (xb - xa < 1e-12) continue;
      const double slope = (iz[u + 1] - iz[u]) / (x1 - x0);  // inverse depth is linear along the segment
      const double ca = (xa - origin) * kSuper;
      for (int c = -RoundAndFloor(-ca).floor; c <= (xb - origin) * kSuper; ++c) {  // from ceil(ca)
        const double x = origin + c * (1.0 / kSuper);
        front[c] = std::max(front[c], iz[u] + (x - x0) * slope);
      }
    }
    for (int u = 0; u < W; ++u) {
      if (row[u] > 0.0f && row[u] * front[cell_of(xp[u])] > limit) shadow[size_t(v) * W + u] = 1;
    }
  }
}

}  // namespace

double AcosPolynomial(double c) {
  const double p =
      1.5707963050 +
      c * (-0.2145988016 +
           c * (0.0889789874 +
                c * (-0.0501743046 + c * (0.0308918810 + c * (-0.0170881256 + c * (0.0066700901 - 0.0012624911 * c))))));
  return std::sqrt(1.0 - c) * p;
}

void StructuredLightStages(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                           RenderedView* out) {
  const CameraIntrinsics& K = clean.intrinsics;
  const int W = clean.depth.width, H = clean.depth.height;
  const size_t N = size_t(W) * H;
  const float* dz = clean.depth.data.data();
  const bool have_normals = clean.normals.width == W && clean.normals.height == H && clean.normals.channels == 3;
  const float* nrm = have_normals ? clean.normals.data.data() : nullptr;
  const double rel_jump = params.tear_relative_jump;

  // 1. Dropouts: projector shadow (and IR-camera occlusion with registered_to_rgb), range, incidence.
  std::vector<uint8_t> ok(N, 0);  // first 1 = shadowed, then 1 = a return survives the dropouts
  const double ir_x = params.registered_to_rgb ? params.rgb_to_ir_offset_x_m : 0.0;
  if (params.projector_shadow) AddShadow(dz, W, H, K.fx, ir_x + params.projector_offset_x_m, params, ok.data());
  if (params.registered_to_rgb) AddShadow(dz, W, H, K.fx, ir_x, params, ok.data());
  // The ray of pixel (u, v) is z * (rx[u], ry[v], 1); cos(theta) = |n . r| / (|n| |r|).
  std::vector<double> rx(W), ry(H);
  for (int u = 0; u < W; ++u) rx[u] = (u - K.cx) / K.fx;
  for (int v = 0; v < H; ++v) ry[v] = (v - K.cy) / K.fy;
  const double cos_cutoff =
      params.incidence_cutoff && params.max_incidence_deg < 90.0 ? std::cos(params.max_incidence_deg * kRadPerDeg) : -1.0;
  const double theta_clamp = params.max_theta_for_noise_deg * kRadPerDeg;
  // Per pixel: theta / (pi/2 - theta) of the noise's theta (clamped; 0 without an incidence angle).
  std::vector<float> ratio(N, 0.0f);
  std::vector<double> cosine(W);  // of one row; -1 = no incidence angle
  for (int v = 0; v < H; ++v) {
    const float* zrow = dz + size_t(v) * W;
    const double yv = ry[v];
    // The rendered normals (branch-free, so the loop vectorises); a pixel without one is -2.
    for (int u = 0; u < W; ++u) {
      double c = -1.0;
      if (have_normals) {
        const float* n = nrm + 3 * (size_t(v) * W + u);
        const double nx = n[0], ny = n[1], nz = n[2];
        const double nn = nx * nx + ny * ny + nz * nz;
        const double cn = std::abs(nx * rx[u] + ny * yv + nz) / std::sqrt(nn * (rx[u] * rx[u] + yv * yv + 1.0));
        c = nn < 1e-12 ? -2.0 : std::min(1.0, cn);
      } else {
        c = -2.0;
      }
      cosine[u] = zrow[u] > 0.0f ? c : -1.0;
    }
    // Without a rendered normal: tangents from neighbours on the same surface (central difference,
    // else one-sided), their cross product the normal.
    for (int u = 0; u < W; ++u) {
      if (cosine[u] != -2.0) continue;
      const float z = zrow[u];
      auto tangent = [&](int du, int dv, double t[3]) {
        const int u0 = u - du, v0 = v - dv, u1 = u + du, v1 = v + dv;
        const float za = u0 >= 0 && v0 >= 0 ? dz[size_t(v0) * W + u0] : 0.0f;
        const float zb = u1 < W && v1 < H ? dz[size_t(v1) * W + u1] : 0.0f;
        const bool ok0 = za > 0 && Connected(za, z, rel_jump), ok1 = zb > 0 && Connected(zb, z, rel_jump);
        if (!ok0 && !ok1) return false;
        const int ua = ok0 ? u0 : u, va = ok0 ? v0 : v, ub = ok1 ? u1 : u, vb = ok1 ? v1 : v;
        const double zla = ok0 ? za : z, zlb = ok1 ? zb : z;
        t[0] = zlb * rx[ub] - zla * rx[ua];
        t[1] = zlb * ry[vb] - zla * ry[va];
        t[2] = zlb - zla;
        return true;
      };
      double tu[3], tv[3];
      cosine[u] = -1.0;
      if (!tangent(1, 0, tu) || !tangent(0, 1, tv)) continue;
      const double nx = tu[1] * tv[2] - tu[2] * tv[1], ny = tu[2] * tv[0] - tu[0] * tv[2],
                   nz = tu[0] * tv[1] - tu[1] * tv[0];
      const double nn = nx * nx + ny * ny + nz * nz;
      if (nn < 1e-30) continue;
      cosine[u] = std::min(1.0, std::abs(nx * rx[u] + ny * yv + nz) / std::sqrt(nn * (rx[u] * rx[u] + yv * yv + 1.0)));
    }
    // The noise's theta ratio (dropped returns too: the lateral jitter at a pixel uses its own theta)
    // and the dropouts.
    float* rrow = ratio.data() + size_t(v) * W;
    uint8_t* orow = ok.data() + size_t(v) * W;
    for (int u = 0; u < W; ++u) {
      const double c = cosine[u];
      const double theta = std::min(AcosPolynomial(std::max(c, 0.0)), theta_clamp);
      rrow[u] = c >= 0.0 ? static_cast<float>(theta / (kHalfPi - theta)) : 0.0f;
      const float z = zrow[u];
      const bool in_range = !params.range_cutoff || (z >= params.min_range_m && z <= params.max_range_m);
      orow[u] = z > 0.0f && orow[u] == 0 && in_range && !(c >= 0.0 && c < cos_cutoff);
    }
  }

  // 2. Lateral noise, 3. axial noise, 4. disparity quantisation, then mask and normals from the
  //    source pixel: one pass; each stage's stream is drawn in raster order, as the reference stages do.
  FastNormalRng lateral(StreamSeed(seed, "", "kinect_lateral")), axial(StreamSeed(seed, "", "kinect_axial"));
  const double lateral_scale = K.fx / params.lateral_reference_fx_px;
  const double fb = params.disparity_focal_px * params.baseline_m;
  const double sub = params.disparity_subpixel, fb_sub = fb * sub;  // z = f b / d, d = steps / sub
  float* oz = out->depth.data.data();
  const bool has_mask = !clean.mask.empty();
  const size_t mc = has_mask ? clean.mask.channels : 0;
  if (have_normals) out->normals = NormalImage(W, H, 3);
  std::vector<double> jitter(params.lateral_noise ? 2 * size_t(W) : 0);  // one row's lateral draws
  for (int v = 0; v < H; ++v) {
    for (double& j : jitter) j = lateral.Normal();
    for (int u = 0; u < W; ++u) {
      const size_t i = size_t(v) * W + u;
      float z = 0.0f;
      int src = -1;
      if (params.lateral_noise) {
        const double sigma_l = lateral_scale * (0.8 + 0.035 * double(ratio[i]));
        const double su = u + sigma_l * jitter[2 * u];
        const double sv = v + sigma_l * jitter[2 * u + 1];
        src = Resample(dz, ok.data(), W, H, su, sv, rel_jump, &z);
      } else if (ok[i]) {
        src = int(i);
        z = dz[i];
      }
      if (src >= 0 && z > 0.0f) {
        double zn = z;
        if (params.axial_noise) {
          const double a = ratio[size_t(src)];
          zn += (0.0012 + 0.0019 * (zn - 0.4) * (zn - 0.4) + 0.0001 * a * a / std::sqrt(zn)) * axial.Normal();
        }
        if (params.quantize_disparity && zn > 0.0) {
          const double steps = RoundNonNegative(fb / zn * sub);
          zn = steps > 0.0 ? fb_sub / steps : 0.0;
        }
        z = zn > 0.0 ? static_cast<float>(zn) : 0.0f;
      } else {
        z = 0.0f;
      }
      oz[i] = z;
      if (!(z > 0.0f)) src = -1;
      if (has_mask) out->mask.data[i * mc] = src < 0 ? 0 : clean.mask.data[size_t(src) * mc];
      if (have_normals && src >= 0) {
        for (int c = 0; c < 3; ++c) out->normals.data[i * 3 + c] = nrm[size_t(src) * 3 + c];
      }
    }
  }
}

}  // namespace perceptbench::kinect_fast
