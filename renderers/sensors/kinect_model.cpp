#include "renderers/sensors/kinect_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "datasets/core/rng.h"
#include "renderers/sensors/fast_normal.h"
#include "renderers/sensors/kinect_model_fast.h"
#include "renderers/sensors/kinect_model_internal.h"
#include "renderers/sensors/kinect_model_simd.h"

namespace perceptbench {
namespace {

using kinect_internal::Connected;
using kinect_internal::Resample;
using kinect_internal::RoundAndFloor;
using kinect_internal::RoundNonNegative;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

}  // namespace

Status KinectNoiseParams::Validate() const {
  auto bad = [](const std::string& field, const std::string& why) {
    return InvalidInput("KinectNoiseParams." + field + ": " + why);
  };
  if (!(min_range_m >= 0.0)) return bad("min_range_m", "must be >= 0");
  if (!(lateral_reference_fx_px > 0.0)) return bad("lateral_reference_fx_px", "must be > 0");
  if (!(max_range_m > min_range_m)) return bad("max_range_m", "must be > min_range_m");
  if (!(max_incidence_deg > 0.0 && max_incidence_deg <= 90.0)) return bad("max_incidence_deg", "must be in (0, 90]");
  if (!std::isfinite(projector_offset_x_m)) return bad("projector_offset_x_m", "must be finite");
  if (!std::isfinite(rgb_to_ir_offset_x_m)) return bad("rgb_to_ir_offset_x_m", "must be finite");
  if (!(shadow_depth_tolerance > 0.0 && shadow_depth_tolerance < 1.0)) {
    return bad("shadow_depth_tolerance", "must be in (0, 1)");
  }
  if (!(tear_relative_jump > 0.0)) return bad("tear_relative_jump", "must be > 0");
  if (!(max_theta_for_noise_deg > 0.0 && max_theta_for_noise_deg < 90.0)) {
    return bad("max_theta_for_noise_deg", "must be in (0, 90)");
  }
  if (!(disparity_focal_px > 0.0)) return bad("disparity_focal_px", "must be > 0");
  if (!(baseline_m > 0.0)) return bad("baseline_m", "must be > 0");
  if (!(disparity_subpixel > 0.0)) return bad("disparity_subpixel", "must be > 0");
  if (!(gaussian_sigma_mm >= 0.0 && std::isfinite(gaussian_sigma_mm))) return bad("gaussian_sigma_mm", "must be >= 0");
  return Status::Ok();
}

double KinectAxialSigma(double z_m, double theta_rad) {
  const double a = theta_rad / (kPi / 2 - theta_rad);
  return 0.0012 + 0.0019 * (z_m - 0.4) * (z_m - 0.4) + 0.0001 / std::sqrt(z_m) * a * a;
}

double KinectLateralSigmaPx(double theta_rad) { return 0.8 + 0.035 * theta_rad / (kPi / 2 - theta_rad); }

double KinectQuantisationStep(double z_m, const KinectNoiseParams& p) {
  return z_m * z_m / (p.disparity_subpixel * p.disparity_focal_px * p.baseline_m);
}

Image<float> ComputeIncidenceAngles(const RenderedView& view, double rel_jump) {
  const DepthImage& depth = view.depth;
  const CameraIntrinsics& K = view.intrinsics;
  const int W = depth.width, H = depth.height;
  Image<float> theta(W, H, 1, -1.0f);
  const bool have_normals = view.normals.width == W && view.normals.height == H && view.normals.channels == 3;
  const float* d = depth.data.data();  // raw row-major access: (u, v) -> d[v * W + u], in range by the loops
  const float* nrm = have_normals ? view.normals.data.data() : nullptr;
  float* out = theta.data.data();
  // Without normals every pixel's tangents read its four neighbours' points: rows v - 1, v, v + 1
  // are unprojected once each (slot v % 3), the same K.Unproject values as computing them per use.
  std::vector<Eigen::Vector3d> rows(have_normals ? 0 : size_t(3) * W);
  auto unproject_row = [&](int v) {
    Eigen::Vector3d* r = rows.data() + size_t(v % 3) * W;
    for (int u = 0; u < W; ++u) {
      const float z = d[size_t(v) * W + u];
      if (z > 0.0f) r[u] = K.Unproject(u, v, z);
    }
  };
  auto point = [&](int u, int v) -> Eigen::Vector3d {
    return have_normals ? K.Unproject(u, v, d[size_t(v) * W + u]) : rows[size_t(v % 3) * W + u];
  };
  if (!have_normals && H > 0) unproject_row(0);
  for (int v = 0; v < H; ++v) {
    if (!have_normals && v + 1 < H) unproject_row(v + 1);
    for (int u = 0; u < W; ++u) {
      const size_t i = size_t(v) * W + u;
      const float z = d[i];
      if (!(z > 0.0f)) continue;
      const Eigen::Vector3d p = point(u, v);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      if (have_normals) n = Eigen::Vector3d(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
      if (n.squaredNorm() < 1e-12) {
        // Tangents from neighbours on the same surface: central difference, else one-sided.
        auto tangent = [&](int du, int dv, Eigen::Vector3d* t) {
          const int u0 = u - du, v0 = v - dv, u1 = u + du, v1 = v + dv;
          const bool ok0 = u0 >= 0 && v0 >= 0 && d[size_t(v0) * W + u0] > 0 &&
                           Connected(d[size_t(v0) * W + u0], z, rel_jump);
          const bool ok1 = u1 < W && v1 < H && d[size_t(v1) * W + u1] > 0 &&
                           Connected(d[size_t(v1) * W + u1], z, rel_jump);
          if (ok0 && ok1) {
            *t = point(u1, v1) - point(u0, v0);
          } else if (ok1) {
            *t = point(u1, v1) - p;
          } else if (ok0) {
            *t = p - point(u0, v0);
          } else {
            return false;
          }
          return true;
        };
        Eigen::Vector3d tu, tv;
        if (!tangent(1, 0, &tu) || !tangent(0, 1, &tv)) continue;
        n = tu.cross(tv);
        if (n.squaredNorm() < 1e-30) continue;
      }
      const double c = std::abs(n.normalized().dot(p.normalized()));
      out[i] = static_cast<float>(std::acos(std::min(1.0, c)));
    }
  }
  return theta;
}

MaskImage ComputeProjectorShadow(const DepthImage& depth, const CameraIntrinsics& K, const KinectNoiseParams& p) {
  const int W = depth.width, H = depth.height;
  MaskImage shadow(W, H, 1, 0);
  const float* dz = depth.data.data();  // raw row-major access, in range by the loops
  uint16_t* sh = shadow.data.data();
  constexpr int kSuper = 2;  // z-buffer cells per projector pixel
  const double shift = K.fx * p.projector_offset_x_m;  // projector column = u - shift / z
  std::vector<double> xp(W);
  std::vector<float> zbuf;
  for (int v = 0; v < H; ++v) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int u = 0; u < W; ++u) {
      const float z = dz[size_t(v) * W + u];
      if (!(z > 0.0f)) continue;
      xp[u] = u - shift / z;
      lo = std::min(lo, xp[u]);
      hi = std::max(hi, xp[u]);
    }
    if (!(lo <= hi)) continue;
    const double origin = std::floor(lo) - 1.0;
    const int n = static_cast<int>(std::ceil((hi - origin) * kSuper)) + 2;
    zbuf.assign(n, std::numeric_limits<float>::infinity());
    auto cell_of = [&](double x) { return RoundAndFloor((x - origin) * kSuper).nearest; };  // x - origin >= 1
    // Rasterise the row as seen from the projector: every connected pair of neighbours is a segment
    // (inverse depth is linear in the image coordinate along a planar segment), plus each point.
    for (int u = 0; u < W; ++u) {
      const float z0 = dz[size_t(v) * W + u];
      if (!(z0 > 0.0f)) continue;
      float& own = zbuf[cell_of(xp[u])];
      own = std::min(own, z0);
      if (u + 1 >= W) continue;
      const float z1 = dz[size_t(v) * W + u + 1];
      if (!(z1 > 0.0f) || !Connected(z0, z1, p.tear_relative_jump)) continue;
      const double x0 = xp[u], x1 = xp[u + 1];
      const double xa = std::min(x0, x1), xb = std::max(x0, x1);
      if (xb - xa < 1e-12) continue;
      const double ca = (xa - origin) * kSuper;  // >= 2: its std::ceil from the exact fraction
      const int c_first = static_cast<int>(ca) + (ca - static_cast<int>(ca) > 0.0);
      for (int c = c_first; c <= (xb - origin) * kSuper; ++c) {
        const double x = origin + static_cast<double>(c) / kSuper;
        const double w = (x - x0) / (x1 - x0);
        const double inv_z = (1.0 - w) / z0 + w / z1;
        zbuf[c] = std::min(zbuf[c], static_cast<float>(1.0 / inv_z));
      }
    }
    for (int u = 0; u < W; ++u) {
      const float z = dz[size_t(v) * W + u];
      if (!(z > 0.0f)) continue;
      if (z > zbuf[cell_of(xp[u])] * (1.0 + p.shadow_depth_tolerance)) sh[size_t(v) * W + u] = 1;
    }
  }
  return shadow;
}

namespace {

// Pixels without a return because the projector does not light them (projector_shadow) or, with
// registered_to_rgb, because the IR camera does not see them; offsets in the render camera's frame.
MaskImage RegistrationShadow(const DepthImage& depth, const CameraIntrinsics& K, const KinectNoiseParams& p) {
  const double ir_x = p.registered_to_rgb ? p.rgb_to_ir_offset_x_m : 0.0;
  KinectNoiseParams from = p;
  MaskImage shadow;
  if (p.projector_shadow) {
    from.projector_offset_x_m = ir_x + p.projector_offset_x_m;
    shadow = ComputeProjectorShadow(depth, K, from);
  }
  if (!p.registered_to_rgb) return shadow;
  from.projector_offset_x_m = ir_x;
  const MaskImage unseen = ComputeProjectorShadow(depth, K, from);
  if (shadow.empty()) return unseen;
  for (size_t i = 0; i < shadow.data.size(); ++i) shadow.data[i] = shadow.data[i] | unseen.data[i];
  return shadow;
}

}  // namespace

namespace {

// The reference stages' normal draws, N(0, 1): two streams (lateral, axial) of std::normal_distribution
// over the harness's Rng, sharing one distribution, as the lateral stage always makes an even number
// of draws (its cached second value is spent before the axial stage). The fast engine's stages are
// kinect_fast::StructuredLightStages.
class StdDraws {
 public:
  explicit StdDraws(uint64_t seed)
      : lateral_(StreamSeed(seed, "", "kinect_lateral")), axial_(StreamSeed(seed, "", "kinect_axial")) {}
  double Lateral() { return unit_(lateral_); }
  double Axial() { return unit_(axial_); }

 private:
  Rng lateral_, axial_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

// What the noise stages read: the clean depth, its valid returns and incidence angles (row-major,
// pixel (u, v) at [v * W + u]; every index is in range by its loop or test).
struct NoiseInputs {
  int W, H;
  const float* dz;       // clean depth, metres
  const uint8_t* ok;     // 1 = a return survives the dropouts
  const float* th;       // incidence angle, radians (-1 = none)
  double theta_clamp;    // max_theta_for_noise_deg in radians
  double noise_theta(size_t i) const {  // i = v * W + u
    const float t = th[i];
    return t < 0.0f ? 0.0 : std::min<double>(t, theta_clamp);
  }
};

// Isotropic Gaussian mode: z += N(0, sigma^2) on every return.
template <class Gauss>
void IsotropicStage(Gauss&& gauss, float* oz, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    float& z = oz[i];
    if (!(z > 0.0f)) continue;
    const double zn = z + gauss();
    z = zn > 0.0 ? static_cast<float>(zn) : 0.0f;
  }
}

// 2. Lateral noise: resample at (u, v) + N(0, sigma_L^2) px per axis; src_of = the source pixel.
template <class Draws>
void LateralStage(const NoiseInputs& in, const KinectNoiseParams& params, double lateral_scale, Draws& draws,
                  float* oz, int* src_of) {
  const int W = in.W, H = in.H;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = size_t(v) * W + u;
      float z_out = 0.0f;
      int src = -1;
      if (params.lateral_noise) {
        const double theta_l = in.dz[i] > 0.0f ? in.noise_theta(i) : 0.0;
        const double sigma_l = lateral_scale * KinectLateralSigmaPx(theta_l);
        const double su = u + sigma_l * draws.Lateral();
        const double sv = v + sigma_l * draws.Lateral();
        src = Resample(in.dz, in.ok, W, H, su, sv, params.tear_relative_jump, &z_out);
      } else if (in.ok[i]) {
        src = v * W + u;
        z_out = in.dz[i];
      }
      src_of[i] = src;
      oz[i] = src < 0 ? 0.0f : z_out;
    }
  }
}

// 3. Axial noise and 4. disparity quantisation; pixels left without a return get src_of = -1.
template <class Draws>
void AxialStage(const NoiseInputs& in, const KinectNoiseParams& params, Draws& draws, float* oz, int* src_of) {
  const double fb = params.disparity_focal_px * params.baseline_m;
  const size_t n = size_t(in.W) * in.H;
  // x / subpixel as x * (1 / subpixel) where that is exact (subpixel a power of two, as the default 8).
  int exponent = 0;
  const bool power_of_two = std::frexp(params.disparity_subpixel, &exponent) == 0.5;
  const double inv_subpixel = 1.0 / params.disparity_subpixel;
  for (size_t i = 0; i < n; ++i) {
    const int src = src_of[i];
    float& z = oz[i];
    if (src < 0 || !(z > 0.0f)) {
      z = 0.0f;
      src_of[i] = -1;
      continue;
    }
    double zn = z;
    if (params.axial_noise) zn += KinectAxialSigma(zn, in.noise_theta(size_t(src))) * draws.Axial();
    if (params.quantize_disparity && zn > 0.0) {
      const double d = fb / zn;
      const double steps = RoundNonNegative(d * params.disparity_subpixel);
      const double dq = power_of_two ? steps * inv_subpixel : steps / params.disparity_subpixel;
      zn = dq > 0.0 ? fb / dq : 0.0;
    }
    if (!(zn > 0.0)) {
      z = 0.0f;
      src_of[i] = -1;
      continue;
    }
    z = static_cast<float>(zn);
  }
}

// 1. Dropouts from the clean geometry: 1 where a return survives range, incidence and shadows.
Image<uint8_t> ValidReturns(const RenderedView& clean, const KinectNoiseParams& params, const Image<float>& theta) {
  const int W = clean.depth.width, H = clean.depth.height;
  MaskImage shadow;
  if (params.projector_shadow || params.registered_to_rgb) {
    shadow = RegistrationShadow(clean.depth, clean.intrinsics, params);
  }
  Image<uint8_t> valid(W, H, 1, 0);
  const float* dz = clean.depth.data.data();
  const float* th = theta.data.data();
  const uint16_t* sh = shadow.empty() ? nullptr : shadow.data.data();
  uint8_t* ok = valid.data.data();
  const double max_theta = params.max_incidence_deg * kDeg;
  for (size_t i = 0; i < size_t(W) * H; ++i) {
    const float z = dz[i];
    if (!(z > 0.0f)) continue;
    if (params.range_cutoff && (z < params.min_range_m || z > params.max_range_m)) continue;
    if (params.incidence_cutoff && th[i] > max_theta) continue;
    if (sh != nullptr && sh[i]) continue;
    ok[i] = 1;
  }
  return valid;
}

Status CheckNoiseInput(const RenderedView& clean) {
  const CameraIntrinsics& K = clean.intrinsics;
  const DepthImage& depth = clean.depth;
  if (depth.empty()) return InvalidInput("ApplyKinectNoise: empty depth image");
  if (depth.width != K.width || depth.height != K.height || depth.channels != 1) {
    return InvalidInput("ApplyKinectNoise: depth is " + std::to_string(depth.width) + "x" +
                        std::to_string(depth.height) + "x" + std::to_string(depth.channels) +
                        " but intrinsics are " + std::to_string(K.width) + "x" + std::to_string(K.height));
  }
  const int W = depth.width, H = depth.height;
  if (!clean.mask.empty() && (clean.mask.width != W || clean.mask.height != H)) {
    return InvalidInput("ApplyKinectNoise: mask size differs from depth");
  }
  if (!clean.normals.empty() && (clean.normals.width != W || clean.normals.height != H || clean.normals.channels != 3)) {
    return InvalidInput("ApplyKinectNoise: normals size differs from depth");
  }
  return Status::Ok();
}

// Mask and normals follow the depth's source pixel (cleared where it has none).
void FollowSources(const RenderedView& clean, const int* src_of, RenderedView* out) {
  const size_t n = size_t(clean.depth.width) * clean.depth.height;
  if (!clean.mask.empty()) {
    const size_t mc = clean.mask.channels;
    for (size_t i = 0; i < n; ++i) out->mask.data[i * mc] = src_of[i] < 0 ? 0 : clean.mask.data[size_t(src_of[i]) * mc];
  }
  if (!clean.normals.empty()) {
    out->normals = NormalImage(clean.normals.width, clean.normals.height, 3);
    for (size_t i = 0; i < n; ++i) {
      if (src_of[i] < 0) continue;
      for (int c = 0; c < 3; ++c) out->normals.data[i * 3 + c] = clean.normals.data[size_t(src_of[i]) * 3 + c];
    }
  }
}

template <class Draws>
void StructuredLightStages(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                           RenderedView* out) {
  const int W = clean.depth.width, H = clean.depth.height;
  const Image<float> theta = ComputeIncidenceAngles(clean, params.tear_relative_jump);
  const Image<uint8_t> valid = ValidReturns(clean, params, theta);
  const NoiseInputs in{W, H, clean.depth.data.data(), valid.data.data(), theta.data.data(),
                       params.max_theta_for_noise_deg * kDeg};
  // Separate streams per stage, so switching one stage off does not change the draws of another.
  Draws draws(seed);
  std::vector<int> src_of(size_t(W) * H, -1);  // linear index of the source pixel, -1 = no return
  LateralStage(in, params, clean.intrinsics.fx / params.lateral_reference_fx_px, draws, out->depth.data.data(),
               src_of.data());
  AxialStage(in, params, draws, out->depth.data.data(), src_of.data());
  FollowSources(clean, src_of.data(), out);
}

}  // namespace

Result<RenderedView> ApplyKinectNoise(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_RETURN_IF_ERROR(CheckNoiseInput(clean));
  RenderedView out;  // every field of `clean`; normals are written by FollowSources, not copied
  out.intrinsics = clean.intrinsics;
  out.T_world_cam = clean.T_world_cam;
  out.depth = clean.depth;
  out.rgb = clean.rgb;
  out.mask = clean.mask;
  const bool fast = params.generator == KinectNoiseParams::Generator::kXoshiroZiggurat;
  const bool lanes = params.generator == KinectNoiseParams::Generator::kXoshiro128Lanes;
  if (params.mode == KinectNoiseParams::Mode::kIsotropicGaussian) {
    const uint64_t stream = StreamSeed(seed, "", "kinect_gaussian");
    const double sigma_m = params.gaussian_sigma_mm * 1e-3;
    float* oz = out.depth.data.data();
    if (lanes) {
      std::vector<float> draws(kinect_simd::LaneNormals::RoundUp(out.depth.data.size()));
      kinect_simd::LaneNormals(stream).Fill(draws.data(), out.depth.data.size());
      size_t k = 0;
      IsotropicStage([&] { return sigma_m * draws[k++]; }, oz, out.depth.data.size());
    } else if (fast) {
      FastNormalRng rng(stream);
      IsotropicStage([&] { return sigma_m * rng.Normal(); }, oz, out.depth.data.size());
    } else {
      Rng rng(stream);
      std::normal_distribution<double> gauss(0.0, sigma_m);
      IsotropicStage([&] { return gauss(rng); }, oz, out.depth.data.size());
    }
    out.normals = clean.normals;
    return out;
  }
  if (lanes) {
    kinect_simd::StructuredLightStages(clean, params, seed, &out);
  } else if (fast) {
    kinect_fast::StructuredLightStages(clean, params, seed, &out);
  } else {
    StructuredLightStages<StdDraws>(clean, params, seed, &out);
  }
  return out;
}

void AddIsotropicNoise(std::vector<Eigen::Vector3f>& points, double sigma_m, uint64_t seed) {
  PB_CHECK(sigma_m >= 0.0) << "AddIsotropicNoise: negative sigma";
  Rng rng(StreamSeed(seed, "", "isotropic_noise"));
  std::normal_distribution<double> gauss(0.0, sigma_m);
  for (auto& p : points) {
    if (!p.allFinite()) continue;
    for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(p[c] + gauss(rng));
  }
}

}  // namespace perceptbench
