// ApplyKinectNoise against a frozen copy of the reference algorithm (namespace kinect_reference below:
// the straightforward per-pixel version with bounds-checked Image::at, std::lround / std::floor /
// std::round and the draws of either engine: std::normal_distribution over Rng, or FastNormalRng).
// With the default engine (mt19937_64) the optimised model must give bit-identical depth, mask,
// normals and rgb for every stage switch, seed, image size and scene, since every experiment's noisy
// results depend on it; the fast engine's stages keep the model and its draws, not its bits
// (ExpectTheSameModelUpToRounding).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "datasets/core/rng.h"
#include "datasets/procedural/primitives.h"
#include "datasets/raycast/ray_caster.h"
#include "renderers/sensors/fast_normal.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench {
namespace kinect_reference {
constexpr double kRefPi = 3.14159265358979323846;
constexpr double kRefDeg = kRefPi / 180.0;

// True if neighbouring depths za, zb (both > 0) lie on one surface (no tear between them).
inline bool RefConnected(float za, float zb, double rel_jump) {
  return std::abs(za - zb) <= rel_jump * std::min(za, zb);
}

double RefKinectAxialSigma(double z_m, double theta_rad) {
  const double a = theta_rad / (kRefPi / 2 - theta_rad);
  return 0.0012 + 0.0019 * (z_m - 0.4) * (z_m - 0.4) + 0.0001 / std::sqrt(z_m) * a * a;
}

double RefKinectLateralSigmaPx(double theta_rad) { return 0.8 + 0.035 * theta_rad / (kRefPi / 2 - theta_rad); }

Image<float> RefComputeIncidenceAngles(const RenderedView& view, double rel_jump) {
  const DepthImage& depth = view.depth;
  const CameraIntrinsics& K = view.intrinsics;
  const int W = depth.width, H = depth.height;
  Image<float> theta(W, H, 1, -1.0f);
  const bool have_normals = view.normals.width == W && view.normals.height == H && view.normals.channels == 3;
  auto point = [&](int u, int v) { return K.Unproject(u, v, depth.at(u, v)); };
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const float z = depth.at(u, v);
      if (!(z > 0.0f)) continue;
      const Eigen::Vector3d p = point(u, v);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      if (have_normals) {
        n = Eigen::Vector3d(view.normals.at(u, v, 0), view.normals.at(u, v, 1), view.normals.at(u, v, 2));
      }
      if (n.squaredNorm() < 1e-12) {
        // Tangents from neighbours on the same surface: central difference, else one-sided.
        auto tangent = [&](int du, int dv, Eigen::Vector3d* t) {
          const int u0 = u - du, v0 = v - dv, u1 = u + du, v1 = v + dv;
          const bool ok0 = u0 >= 0 && v0 >= 0 && depth.at(u0, v0) > 0 && RefConnected(depth.at(u0, v0), z, rel_jump);
          const bool ok1 = u1 < W && v1 < H && depth.at(u1, v1) > 0 && RefConnected(depth.at(u1, v1), z, rel_jump);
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
      theta.at(u, v) = static_cast<float>(std::acos(std::min(1.0, c)));
    }
  }
  return theta;
}

MaskImage RefComputeProjectorShadow(const DepthImage& depth, const CameraIntrinsics& K, const KinectNoiseParams& p) {
  const int W = depth.width, H = depth.height;
  MaskImage shadow(W, H, 1, 0);
  constexpr int kSuper = 2;  // z-buffer cells per projector pixel
  const double shift = K.fx * p.projector_offset_x_m;  // projector column = u - shift / z
  std::vector<double> xp(W);
  std::vector<float> zbuf;
  for (int v = 0; v < H; ++v) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int u = 0; u < W; ++u) {
      const float z = depth.at(u, v);
      if (!(z > 0.0f)) continue;
      xp[u] = u - shift / z;
      lo = std::min(lo, xp[u]);
      hi = std::max(hi, xp[u]);
    }
    if (!(lo <= hi)) continue;
    const double origin = std::floor(lo) - 1.0;
    const int n = static_cast<int>(std::ceil((hi - origin) * kSuper)) + 2;
    zbuf.assign(n, std::numeric_limits<float>::infinity());
    auto cell_of = [&](double x) { return static_cast<int>(std::lround((x - origin) * kSuper)); };
    // Rasterise the row as seen from the projector: every connected pair of neighbours is a segment
    // (inverse depth is linear in the image coordinate along a planar segment), plus each point.
    for (int u = 0; u < W; ++u) {
      const float z0 = depth.at(u, v);
      if (!(z0 > 0.0f)) continue;
      float& own = zbuf[cell_of(xp[u])];
      own = std::min(own, z0);
      if (u + 1 >= W) continue;
      const float z1 = depth.at(u + 1, v);
      if (!(z1 > 0.0f) || !RefConnected(z0, z1, p.tear_relative_jump)) continue;
      const double x0 = xp[u], x1 = xp[u + 1];
      const double xa = std::min(x0, x1), xb = std::max(x0, x1);
      if (xb - xa < 1e-12) continue;
      for (int c = static_cast<int>(std::ceil((xa - origin) * kSuper)); c <= (xb - origin) * kSuper; ++c) {
        const double x = origin + static_cast<double>(c) / kSuper;
        const double w = (x - x0) / (x1 - x0);
        const double inv_z = (1.0 - w) / z0 + w / z1;
        zbuf[c] = std::min(zbuf[c], static_cast<float>(1.0 / inv_z));
      }
    }
    for (int u = 0; u < W; ++u) {
      const float z = depth.at(u, v);
      if (!(z > 0.0f)) continue;
      if (z > zbuf[cell_of(xp[u])] * (1.0 + p.shadow_depth_tolerance)) shadow.at(u, v) = 1;
    }
  }
  return shadow;
}

// Projector shadow and, with registered_to_rgb, IR-camera occlusion; offsets in the render camera's frame.
MaskImage RefRegistrationShadow(const DepthImage& depth, const CameraIntrinsics& K, const KinectNoiseParams& p) {
  const double ir_x = p.registered_to_rgb ? p.rgb_to_ir_offset_x_m : 0.0;
  KinectNoiseParams from = p;
  MaskImage shadow;
  if (p.projector_shadow) {
    from.projector_offset_x_m = ir_x + p.projector_offset_x_m;
    shadow = RefComputeProjectorShadow(depth, K, from);
  }
  if (!p.registered_to_rgb) return shadow;
  from.projector_offset_x_m = ir_x;
  const MaskImage unseen = RefComputeProjectorShadow(depth, K, from);
  if (shadow.empty()) return unseen;
  for (size_t i = 0; i < shadow.data.size(); ++i) shadow.data[i] = shadow.data[i] | unseen.data[i];
  return shadow;
}

Result<RenderedView> RefApplyKinectNoise(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  const CameraIntrinsics& K = clean.intrinsics;
  const DepthImage& depth = clean.depth;
  if (depth.empty()) return InvalidInput("ApplyKinectNoise: empty depth image");
  if (depth.width != K.width || depth.height != K.height || depth.channels != 1) {
    return InvalidInput("ApplyKinectNoise: depth is " + std::to_string(depth.width) + "x" +
                        std::to_string(depth.height) + "x" + std::to_string(depth.channels) +
                        " but intrinsics are " + std::to_string(K.width) + "x" + std::to_string(K.height));
  }
  const int W = depth.width, H = depth.height;
  const bool has_mask = !clean.mask.empty();
  const bool has_normals = !clean.normals.empty();
  if (has_mask && (clean.mask.width != W || clean.mask.height != H)) {
    return InvalidInput("ApplyKinectNoise: mask size differs from depth");
  }
  if (has_normals && (clean.normals.width != W || clean.normals.height != H || clean.normals.channels != 3)) {
    return InvalidInput("ApplyKinectNoise: normals size differs from depth");
  }
  RenderedView out = clean;
  const bool fast = params.generator == KinectNoiseParams::Generator::kXoshiroZiggurat;

  if (params.mode == KinectNoiseParams::Mode::kIsotropicGaussian) {
    Rng rng(StreamSeed(seed, "", "kinect_gaussian"));
    FastNormalRng fast_rng(StreamSeed(seed, "", "kinect_gaussian"));
    const double sigma_m = params.gaussian_sigma_mm * 1e-3;
    std::normal_distribution<double> gauss(0.0, sigma_m);
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        float& z = out.depth.at(u, v);
        if (!(z > 0.0f)) continue;
        const double zn = z + (fast ? sigma_m * fast_rng.Normal() : gauss(rng));
        z = zn > 0.0 ? static_cast<float>(zn) : 0.0f;
      }
    }
    return out;
  }

  // 1. Incidence and dropouts, from the clean geometry.
  const Image<float> theta = RefComputeIncidenceAngles(clean, params.tear_relative_jump);
  MaskImage shadow;
  if (params.projector_shadow || params.registered_to_rgb) shadow = RefRegistrationShadow(depth, K, params);
  Image<uint8_t> valid(W, H, 1, 0);
  const double max_theta = params.max_incidence_deg * kRefDeg;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const float z = depth.at(u, v);
      if (!(z > 0.0f)) continue;
      if (params.range_cutoff && (z < params.min_range_m || z > params.max_range_m)) continue;
      if (params.incidence_cutoff && theta.at(u, v) > max_theta) continue;
      if (!shadow.empty() && shadow.at(u, v)) continue;
      valid.at(u, v) = 1;
    }
  }
  const double theta_clamp = params.max_theta_for_noise_deg * kRefDeg;
  auto noise_theta = [&](int u, int v) {
    const float t = theta.at(u, v);
    return t < 0.0f ? 0.0 : std::min<double>(t, theta_clamp);
  };

  // 2. Lateral noise: resample at a jittered position (separate streams per stage, so switching one
  //    stage off does not change the draws of another).
  Rng rng_lateral(StreamSeed(seed, "", "kinect_lateral"));
  Rng rng_axial(StreamSeed(seed, "", "kinect_axial"));
  std::normal_distribution<double> unit(0.0, 1.0);
  FastNormalRng fast_lateral(StreamSeed(seed, "", "kinect_lateral"));
  FastNormalRng fast_axial(StreamSeed(seed, "", "kinect_axial"));
  auto lateral_draw = [&] { return fast ? fast_lateral.Normal() : unit(rng_lateral); };
  auto axial_draw = [&] { return fast ? fast_axial.Normal() : unit(rng_axial); };
  const double lateral_scale = clean.intrinsics.fx / params.lateral_reference_fx_px;
  Image<int> source(W, H, 1, -1);  // linear index of the nearest source pixel, -1 = no return
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      float z_out = 0.0f;
      int src = -1;
      if (params.lateral_noise) {
        const double sigma_l = lateral_scale * RefKinectLateralSigmaPx(depth.at(u, v) > 0.0f ? noise_theta(u, v) : 0.0);
        const double su = u + sigma_l * lateral_draw();
        const double sv = v + sigma_l * lateral_draw();
        const int nu = static_cast<int>(std::lround(su)), nv = static_cast<int>(std::lround(sv));
        if (nu >= 0 && nu < W && nv >= 0 && nv < H && valid.at(nu, nv)) {
          src = nv * W + nu;
          z_out = depth.at(nu, nv);
          // Bilinear when the four neighbours are valid and on one surface (no mixing across edges).
          const int u0 = static_cast<int>(std::floor(su)), v0 = static_cast<int>(std::floor(sv));
          if (u0 >= 0 && v0 >= 0 && u0 + 1 < W && v0 + 1 < H && valid.at(u0, v0) && valid.at(u0 + 1, v0) &&
              valid.at(u0, v0 + 1) && valid.at(u0 + 1, v0 + 1)) {
            const float z00 = depth.at(u0, v0), z10 = depth.at(u0 + 1, v0);
            const float z01 = depth.at(u0, v0 + 1), z11 = depth.at(u0 + 1, v0 + 1);
            const double r = params.tear_relative_jump;
            if (RefConnected(z00, z10, r) && RefConnected(z00, z01, r) && RefConnected(z00, z11, r) &&
                RefConnected(z10, z01, r) && RefConnected(z10, z11, r) && RefConnected(z01, z11, r)) {
              const double a = su - u0, b = sv - v0;
              z_out = static_cast<float>((1 - a) * (1 - b) * z00 + a * (1 - b) * z10 + (1 - a) * b * z01 +
                                         a * b * z11);
            }
          }
        }
      } else if (valid.at(u, v)) {
        src = v * W + u;
        z_out = depth.at(u, v);
      }
      source.at(u, v) = src;
      out.depth.at(u, v) = z_out;
    }
  }

  // 3. Axial noise and 4. disparity quantisation.
  const double fb = params.disparity_focal_px * params.baseline_m;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const int src = source.at(u, v);
      float& z = out.depth.at(u, v);
      if (src < 0 || !(z > 0.0f)) {
        z = 0.0f;
        source.at(u, v) = -1;
        continue;
      }
      double zn = z;
      if (params.axial_noise) zn += RefKinectAxialSigma(zn, noise_theta(src % W, src / W)) * axial_draw();
      if (params.quantize_disparity && zn > 0.0) {
        const double d = fb / zn;
        const double dq = std::round(d * params.disparity_subpixel) / params.disparity_subpixel;
        zn = dq > 0.0 ? fb / dq : 0.0;
      }
      if (!(zn > 0.0)) {
        z = 0.0f;
        source.at(u, v) = -1;
        continue;
      }
      z = static_cast<float>(zn);
    }
  }

  // Mask and normals follow the depth's source pixel.
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const int src = source.at(u, v);
      const int su = src < 0 ? 0 : src % W, sv = src < 0 ? 0 : src / W;
      if (has_mask) out.mask.at(u, v) = src < 0 ? 0 : clean.mask.at(su, sv);
      if (has_normals) {
        for (int c = 0; c < 3; ++c) out.normals.at(u, v, c) = src < 0 ? 0.0f : clean.normals.at(su, sv, c);
      }
    }
  }
  return out;
}

}  // namespace kinect_reference

namespace {

Pose EqPose(double x, double y, double z, double yaw_rad = 0.0, double pitch_rad = 0.0) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.rotate(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()));
  T.rotate(Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitX()));
  return T;
}

// Ray-cast clean views with edges, tilted and grazing surfaces, near and far dropouts (0.3 m box,
// 5 m wall), holes (background) and both normal sources (rendered normals, depth gradients).
std::vector<RenderedView> EqViews() {
  static const Mesh sphere = procedural::MakeIcosphere(0.3, 4);
  static const Mesh box = procedural::MakeBox(0.4, 0.3, 0.5);
  static const Mesh small_box = procedural::MakeBox(0.1, 0.1, 0.1);
  static const Mesh cylinder = procedural::MakeCylinder(0.15, 0.6, 32);
  static const Mesh wall = procedural::MakePlane(12, 12);
  static const Mesh floor_plane = procedural::MakePlane(6, 6);
  struct Scene {
    std::vector<std::pair<const Mesh*, Pose>> items;
    int width, height;
    bool normals;
  };
  const std::vector<Scene> scenes = {
      {{{&sphere, EqPose(0.1, 0, 1.2)}, {&wall, EqPose(0, 0, 2.5)}}, 320, 240, true},
      {{{&box, EqPose(-0.2, 0.05, 1.6, 0.6, 0.3)}, {&cylinder, EqPose(0.35, 0, 2.0, 0, 1.2)},
        {&floor_plane, EqPose(0, 0.5, 2.5, 0, 1.45)}, {&wall, EqPose(0, 0, 5.0)}}, 320, 240, false},
      {{{&small_box, EqPose(0.02, 0, 0.3)}, {&sphere, EqPose(-0.3, 0.1, 3.8)}, {&wall, EqPose(0.5, 0, 3.0, 1.3)}},
       160, 120, true},
      {{{&sphere, EqPose(-0.2, 0, 1.0)}, {&box, EqPose(0.3, 0.1, 1.8, 0.4)}, {&wall, EqPose(0, 0, 3.5, 0.5)}},
       640, 480, true},
  };
  std::vector<RenderedView> views;
  for (const Scene& s : scenes) {
    std::vector<uint16_t> ids;
    for (size_t i = 0; i < s.items.size(); ++i) ids.push_back(static_cast<uint16_t>(i + 1));
    auto rc = RayCaster::Build(s.items, ids);
    EXPECT_TRUE(rc.ok()) << rc.status().message();
    RayCastOptions opt;
    opt.normals = s.normals;
    RenderedView view = RayCastView(*rc, CameraIntrinsics::KinectV1(s.width, s.height), Pose::Identity(), opt);
    view.rgb = RgbImage(s.width, s.height, 3, 90);
    views.push_back(std::move(view));
  }
  return views;
}

// Stage switches and parameter values that take every branch of the model.
std::vector<KinectNoiseParams> EqParamSets() {
  std::vector<KinectNoiseParams> sets(10);
  sets[1].lateral_noise = false;
  sets[2].axial_noise = false;
  sets[3].quantize_disparity = false;
  sets[4].projector_shadow = false;
  sets[4].incidence_cutoff = false;
  sets[5].range_cutoff = false;
  sets[5].projector_offset_x_m = -0.075;
  sets[5].tear_relative_jump = 0.01;
  sets[6].mode = KinectNoiseParams::Mode::kIsotropicGaussian;
  sets[6].gaussian_sigma_mm = 3.0;
  sets[7].lateral_reference_fx_px = 200.0;  // sigma_L > 2 px: jitter leaves the image at the borders
  sets[7].max_theta_for_noise_deg = 60.0;
  sets[7].shadow_depth_tolerance = 0.002;
  sets[8].registered_to_rgb = true;
  sets[9].registered_to_rgb = true;
  sets[9].projector_shadow = false;
  return sets;
}

template <class T>
bool SameBits(const Image<T>& a, const Image<T>& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels && a.data.size() == b.data.size() &&
         std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(T)) == 0;
}

template <class T>
int CountDifferences(const Image<T>& a, const Image<T>& b) {
  if (a.data.size() != b.data.size()) return -1;
  int n = 0;
  for (size_t i = 0; i < a.data.size(); ++i) n += std::memcmp(&a.data[i], &b.data[i], sizeof(T)) != 0;
  return n;
}

TEST(KinectModelEquivalenceTest, StagesMatchTheReferenceBitForBit) {
  for (const RenderedView& view : EqViews()) {
    for (double jump : {0.05, 0.01}) {
      const Image<float> theta = ComputeIncidenceAngles(view, jump);
      const Image<float> ref_theta = kinect_reference::RefComputeIncidenceAngles(view, jump);
      EXPECT_TRUE(SameBits(theta, ref_theta)) << view.depth.width << " px, differing: "
                                              << CountDifferences(theta, ref_theta);
    }
    for (const KinectNoiseParams& p : EqParamSets()) {
      const MaskImage shadow = ComputeProjectorShadow(view.depth, view.intrinsics, p);
      const MaskImage ref_shadow = kinect_reference::RefComputeProjectorShadow(view.depth, view.intrinsics, p);
      EXPECT_TRUE(SameBits(shadow, ref_shadow)) << CountDifferences(shadow, ref_shadow);
    }
  }
}

// The fast engine's stages (renderers/sensors/kinect_model_fast.h) against the reference with the
// same draws: they keep the model but not its bits. Every return common to both is within 1e-6 z of
// the reference or, with quantisation, one disparity step z^2 / (8 f b) from it (a rounding at half a
// step); at most 0.1 % of the pixels differ by more than 1e-6 z, or in having a return (a threshold
// met by rounding), or in the mask.
void ExpectTheSameModelUpToRounding(const RenderedView& fast, const RenderedView& ref, const KinectNoiseParams& p,
                                    const std::string& where) {
  ASSERT_EQ(fast.depth.data.size(), ref.depth.data.size()) << where;
  ASSERT_EQ(fast.mask.data.size(), ref.mask.data.size()) << where;
  ASSERT_EQ(fast.normals.data.size(), ref.normals.data.size()) << where;
  const size_t n = ref.depth.data.size();
  size_t other_return = 0, beyond_rounding = 0, other_mask = 0;
  double worst_in_steps = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const float zf = fast.depth.data[i], zr = ref.depth.data[i];
    if ((zf > 0) != (zr > 0)) {
      ++other_return;
      continue;
    }
    if (!ref.mask.empty()) other_mask += fast.mask.data[i * ref.mask.channels] != ref.mask.data[i * ref.mask.channels];
    if (!(zr > 0)) continue;
    const double diff = std::abs(double(zf) - double(zr));
    if (diff <= 1e-6 * zr) continue;
    ++beyond_rounding;
    const double step = p.quantize_disparity ? KinectQuantisationStep(zr, p) : 0.0;
    worst_in_steps = std::max(worst_in_steps, step > 0 ? diff / step : std::numeric_limits<double>::infinity());
  }
  EXPECT_LE(worst_in_steps, 1.01) << where;
  EXPECT_LE(other_return, n / 1000) << where;
  EXPECT_LE(beyond_rounding, n / 1000) << where;
  EXPECT_LE(other_mask, n / 1000) << where;
}

TEST(KinectModelEquivalenceTest, NoisyViewsMatchTheReference) {
  std::vector<KinectNoiseParams> sets = EqParamSets();
  const size_t per_engine = sets.size();
  for (size_t s = 0; s < per_engine; ++s) {
    sets.push_back(sets[s]);
    sets.back().generator = KinectNoiseParams::Generator::kXoshiroZiggurat;
  }
  int compared = 0, with_returns = 0;
  for (const RenderedView& view : EqViews()) {
    for (size_t s = 0; s < sets.size(); ++s) {
      for (uint64_t seed : {1ull, 2ull, 0x9e3779b97f4a7c15ull}) {
        const auto fast = ApplyKinectNoise(view, sets[s], seed);
        const auto ref = kinect_reference::RefApplyKinectNoise(view, sets[s], seed);
        ASSERT_TRUE(fast.ok() && ref.ok());
        const std::string where = std::to_string(view.depth.width) + " px, set " + std::to_string(s % per_engine) +
                                  (s < per_engine ? " (mt19937_64)" : " (xoshiro256pp_ziggurat)") + ", seed " +
                                  std::to_string(seed);
        EXPECT_TRUE(SameBits(fast->rgb, ref->rgb)) << where;
        if (s < per_engine) {
          EXPECT_TRUE(SameBits(fast->depth, ref->depth)) << where << ": " << CountDifferences(fast->depth, ref->depth);
          EXPECT_TRUE(SameBits(fast->mask, ref->mask)) << where;
          EXPECT_TRUE(SameBits(fast->normals, ref->normals)) << where;
        } else {
          ExpectTheSameModelUpToRounding(*fast, *ref, sets[s], where);
        }
        ++compared;
        with_returns += std::count_if(ref->depth.data.begin(), ref->depth.data.end(), [](float z) { return z > 0; }) >
                        ref->depth.data.size() / 4;
      }
    }
  }
  EXPECT_EQ(compared, 4 * 10 * 2 * 3);
  EXPECT_GT(with_returns, compared / 2);  // the comparison covers views with many returns, not empty ones
}

}  // namespace
}  // namespace perceptbench
