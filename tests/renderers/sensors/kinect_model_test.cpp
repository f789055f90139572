#include "renderers/sensors/kinect_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "datasets/procedural/primitives.h"
#include "datasets/raycast/ray_caster.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

using test_support::kPi;

Pose KinectTranslation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Clean view (depth, mask, normals) of posed meshes from an identity camera, by ray casting.
RenderedView CleanView(const std::vector<std::pair<const Mesh*, Pose>>& items, const CameraIntrinsics& K,
                       bool normals = true) {
  std::vector<uint16_t> ids;
  for (size_t i = 0; i < items.size(); ++i) ids.push_back(static_cast<uint16_t>(i + 1));
  auto rc = RayCaster::Build(items, ids);
  EXPECT_TRUE(rc.ok()) << rc.status().message();
  RayCastOptions opt;
  opt.normals = normals;
  return RayCastView(*rc, K, Pose::Identity(), opt);
}

RenderedView PlaneAt(double z, const CameraIntrinsics& K, double tilt_rad = 0.0) {
  static const Mesh plane = procedural::MakePlane(40, 40);
  Pose T = KinectTranslation(0, 0, z);
  T.rotate(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()));
  return CleanView({{&plane, T}}, K);
}

// The tests of the model's statistics and dropouts run with all three engines: the default mt19937_64
// draws (the reference stages), the fast xoshiro256++ / ziggurat stages of long sequences and the
// xoshiro128++ lanes / Box-Muller stages in vectorised float passes.
constexpr KinectNoiseParams::Generator kEngines[] = {KinectNoiseParams::Generator::kMt19937_64,
                                                     KinectNoiseParams::Generator::kXoshiroZiggurat,
                                                     KinectNoiseParams::Generator::kXoshiro128Lanes};
const char* EngineName(KinectNoiseParams::Generator g) {
  for (const auto& [value, name] : EnumNames(g)) {
    if (value == g) return name;
  }
  return "?";
}
KinectNoiseParams WithEngine(KinectNoiseParams p, KinectNoiseParams::Generator g) {
  p.generator = g;
  return p;
}

KinectNoiseParams OnlyAxial() {
  KinectNoiseParams p;
  p.range_cutoff = p.incidence_cutoff = p.projector_shadow = p.lateral_noise = p.quantize_disparity = false;
  return p;
}

struct Stats {
  double mean = 0, sd = 0;
  int n = 0;
};
// Residual statistics over pixels with a return in both images, optionally normalised per pixel.
Stats Residuals(const RenderedView& clean, const RenderedView& noisy, int margin = 0) {
  double s = 0, s2 = 0;
  int n = 0;
  for (int v = margin; v < clean.depth.height - margin; ++v)
    for (int u = margin; u < clean.depth.width - margin; ++u) {
      const float z0 = clean.depth.at(u, v), z1 = noisy.depth.at(u, v);
      if (z0 <= 0 || z1 <= 0) continue;
      const double r = z1 - z0;
      s += r;
      s2 += r * r;
      ++n;
    }
  Stats st;
  st.n = n;
  st.mean = s / n;
  st.sd = std::sqrt(std::max(0.0, s2 / n - st.mean * st.mean));
  return st;
}

TEST(KinectModelTest, ValidateNamesTheField) {
  EXPECT_TRUE(KinectNoiseParams().Validate().ok());
  KinectNoiseParams p;
  p.max_range_m = 0.1;
  EXPECT_NE(p.Validate().message().find("max_range_m"), std::string::npos);
  p = {};
  p.baseline_m = 0;
  EXPECT_NE(p.Validate().message().find("baseline_m"), std::string::npos);
  p = {};
  p.max_incidence_deg = 95;
  EXPECT_NE(p.Validate().message().find("max_incidence_deg"), std::string::npos);
  p = {};
  p.gaussian_sigma_mm = -1;
  EXPECT_NE(p.Validate().message().find("gaussian_sigma_mm"), std::string::npos);
  const RenderedView empty;
  EXPECT_FALSE(ApplyKinectNoise(empty, KinectNoiseParams(), 1).ok());
}

TEST(KinectModelTest, ModelFormulas) {
  // Nguyen et al. 2012: sigma_z(1 m, 0) = 0.0012 + 0.0019 * 0.36; sigma_L(0) = 0.8 px.
  EXPECT_NEAR(KinectAxialSigma(1.0, 0.0), 0.001884, 1e-9);
  EXPECT_NEAR(KinectAxialSigma(3.0, 0.0), 0.0012 + 0.0019 * 2.6 * 2.6, 1e-12);
  EXPECT_GT(KinectAxialSigma(1.0, 70 * kPi / 180), KinectAxialSigma(1.0, 0.0) + 0.0005);
  EXPECT_NEAR(KinectLateralSigmaPx(0.0), 0.8, 1e-12);
  EXPECT_NEAR(KinectLateralSigmaPx(kPi / 4), 0.835, 1e-12);
  EXPECT_NEAR(KinectQuantisationStep(2.0, KinectNoiseParams()), 4.0 / (8 * 580 * 0.075), 1e-12);
}

// Axial noise on many pixels of a fronto-parallel plane, without quantisation: sd within 10% of the
// model's sigma_z at 1 m and at 3 m (central region, where theta < 12 deg adds < 0.1% to sigma_z).
TEST(KinectModelTest, AxialNoiseMatchesModelAt1mAnd3m) {
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    for (double z : {1.0, 3.0}) {
      const RenderedView clean = PlaneAt(z, K);
      KinectNoiseParams p = WithEngine(OnlyAxial(), engine);
      const auto noisy = ApplyKinectNoise(clean, p, 17);
      ASSERT_TRUE(noisy.ok()) << noisy.status().message();
      const Stats st = Residuals(clean, *noisy, 140);
      const double model = KinectAxialSigma(z, 0.0);
      ASSERT_GT(st.n, 50000);
      EXPECT_NEAR(st.sd, model, 0.10 * model) << "z = " << z;
      EXPECT_NEAR(st.sd, model, 0.02 * model) << "z = " << z;  // what 70k samples actually give
      EXPECT_NEAR(st.mean, 0.0, 0.05 * model);
      std::printf("[ measured ] %s: axial sigma at %.0f m: %.3f mm (model %.3f mm, n = %d)\n", EngineName(engine),
                  z, st.sd * 1e3, model * 1e3, st.n);
    }
  }
}

// With every stage on (lateral jitter is invisible on a constant plane; no dropouts inside 0.5-4 m at
// small incidence), the spread is the model's sigma combined with the quantisation's step^2 / 12.
TEST(KinectModelTest, FullModelNoiseAccountsForQuantisation) {
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    for (double z : {1.0, 3.0}) {
      const RenderedView clean = PlaneAt(z, K);
      const auto noisy = ApplyKinectNoise(clean, WithEngine(KinectNoiseParams(), engine), 5);
      ASSERT_TRUE(noisy.ok());
      const Stats st = Residuals(clean, *noisy, 140);
      const double sigma = KinectAxialSigma(z, 0.0), step = KinectQuantisationStep(z, KinectNoiseParams());
      const double expected = std::sqrt(sigma * sigma + step * step / 12.0);
      EXPECT_NEAR(st.sd, expected, 0.10 * expected) << "z = " << z;
      std::printf("[ measured ] %s: full-model sigma at %.0f m: %.3f mm (sqrt(sigma^2 + step^2/12) = %.3f mm)\n",
                  EngineName(engine), z, st.sd * 1e3, expected * 1e3);
    }
  }
}

// Lateral noise alone at a vertical depth edge (a fronto-parallel plane at 1 m covering x < 0 in front
// of a wall at 1.5 m; the edge falls between columns 319 and 320): a pixel k columns from the edge takes
// the other surface's depth when its jittered column rounds across it, with probability
// Phi((-0.5 - k) / sigma_L), sigma_L = 0.8 px (640 x 480 at the reference fx, theta < 7 deg in the
// central rows, where sigma_L < 0.803 px). Measured for k = 0, 1, 2 over 20 seeds, within 4 binomial
// standard errors.
TEST(KinectModelTest, LateralJitterMovesAnEdgeBySigmaL) {
  static const Mesh front = procedural::MakePlane(2, 2), wall = procedural::MakePlane(40, 40);
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  const RenderedView clean = CleanView({{&front, KinectTranslation(-1.0, 0, 1.0)}, {&wall, KinectTranslation(0, 0, 1.5)}}, K);
  ASSERT_LT(clean.depth.at(319, 240), 1.25f);
  ASSERT_GT(clean.depth.at(320, 240), 1.25f);
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    KinectNoiseParams p = WithEngine(KinectNoiseParams(), engine);
    p.axial_noise = p.quantize_disparity = p.projector_shadow = p.incidence_cutoff = false;
    int crossed[3] = {0, 0, 0}, n = 0;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const auto noisy = ApplyKinectNoise(clean, p, seed);
      ASSERT_TRUE(noisy.ok());
      for (int v = 180; v < 300; ++v, n += 2) {
        for (int k = 0; k < 3; ++k) {
          crossed[k] += noisy->depth.at(320 + k, v) > 0 && noisy->depth.at(320 + k, v) < 1.25f;  // took the front
          crossed[k] += noisy->depth.at(319 - k, v) > 1.25f;                                     // took the wall
        }
      }
    }
    for (int k = 0; k < 3; ++k) {
      const double expected = 0.5 * std::erfc((0.5 + k) / 0.8 / std::sqrt(2.0));
      const double measured = double(crossed[k]) / n;
      EXPECT_NEAR(measured, expected, 4.0 * std::sqrt(expected * (1 - expected) / n) + 1e-4) << "k = " << k;
      std::printf("[ measured ] %s: P(edge crossed) at %d px %.4f (Phi((-0.5 - k) / 0.8) = %.4f, n = %d)\n",
                  EngineName(engine), k, measured, expected, n);
    }
  }
}

TEST(KinectModelTest, QuantisationStepIsZSquaredOverEightFB) {
  // A slanted plane spanning ~1.8-2.2 m; with only quantisation on, output depths take discrete
  // levels fb / (k / 8) whose spacing near 2 m equals z^2 / (f b) / 8.
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  const RenderedView clean = PlaneAt(2.0, K, 0.35);
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    KinectNoiseParams p = WithEngine(OnlyAxial(), engine);
    p.axial_noise = false;
    p.quantize_disparity = true;
    const auto noisy = ApplyKinectNoise(clean, p, 1);
    ASSERT_TRUE(noisy.ok());
    std::set<float> levels;
    double max_err = 0;
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const float z = noisy->depth.at(u, v);
        if (z <= 0) continue;
        levels.insert(z);
        max_err = std::max(max_err, std::abs(z - clean.depth.at(u, v)) / KinectQuantisationStep(z, p));
      }
    EXPECT_LE(max_err, 0.5 + 1e-3);  // rounding to the nearest level
    std::vector<float> lv(levels.begin(), levels.end());
    ASSERT_GT(lv.size(), 10u);
    int checked = 0;
    for (size_t i = 0; i + 1 < lv.size(); ++i) {
      const double mid = 0.5 * (lv[i] + lv[i + 1]);
      if (std::abs(mid - 2.0) > 0.1) continue;
      // Adjacent disparity levels d and d - 1/8: dz = fb/(d - 1/8) - fb/d ~ z^2 / (8 f b).
      EXPECT_NEAR(lv[i + 1] - lv[i], KinectQuantisationStep(mid, p), 0.01 * KinectQuantisationStep(mid, p));
      ++checked;
    }
    EXPECT_GT(checked, 3);
  }
}

TEST(KinectModelTest, RangeCutoffs) {
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(160, 120);
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    KinectNoiseParams p = WithEngine(KinectNoiseParams(), engine);
    p.lateral_noise = p.axial_noise = p.quantize_disparity = false;
    auto count = [&](double z) {
      const auto out = ApplyKinectNoise(PlaneAt(z, K), p, 3);
      EXPECT_TRUE(out.ok());
      int n = 0;
      for (float d : out->depth.data) n += d > 0;
      return n;
    };
    EXPECT_EQ(count(0.45), 0);
    EXPECT_EQ(count(4.2), 0);
    EXPECT_EQ(count(2.0), K.width * K.height);
    p.range_cutoff = false;
    EXPECT_EQ(count(4.2), K.width * K.height);
  }
}

TEST(KinectModelTest, IncidenceCutoffAtEightyDegrees) {
  // A plane tilted 75 deg about the camera y axis: theta (normal vs ray) runs from ~50 to ~90 deg
  // across the image columns.
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(320, 240);
  const RenderedView clean = PlaneAt(2.0, K, 75 * kPi / 180);
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    KinectNoiseParams p = WithEngine(KinectNoiseParams(), engine);
    p.lateral_noise = p.axial_noise = p.quantize_disparity = p.range_cutoff = p.projector_shadow = false;
    const auto out = ApplyKinectNoise(clean, p, 3);
    ASSERT_TRUE(out.ok());
    const Image<float> theta = ComputeIncidenceAngles(clean);
    int above = 0, below = 0;
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        if (clean.depth.at(u, v) <= 0) continue;
        const double t = theta.at(u, v) * 180 / kPi;
        // The fast engine cuts on the cosine with its own acos (2.2e-8 rad): a pixel at the cut can fall either side.
        if (std::abs(t - 80.0) < 1e-3) continue;
        if (t > 80.0) {
          EXPECT_EQ(out->depth.at(u, v), 0.0f);
          EXPECT_EQ(out->mask.at(u, v), 0);
          ++above;
        } else {
          EXPECT_GT(out->depth.at(u, v), 0.0f);
          ++below;
        }
      }
    EXPECT_GT(above, 1000);
    EXPECT_GT(below, 1000);
  }
}

TEST(KinectModelTest, IncidenceFromDepthGradientsMatchesNormals) {
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(160, 120);
  RenderedView with_normals = PlaneAt(1.5, K, 0.6);
  RenderedView without = with_normals;
  without.normals = NormalImage();
  const Image<float> a = ComputeIncidenceAngles(with_normals), b = ComputeIncidenceAngles(without);
  double max_diff = 0;
  for (size_t i = 0; i < a.data.size(); ++i) max_diff = std::max<double>(max_diff, std::abs(a.data[i] - b.data[i]));
  EXPECT_LT(max_diff, 1e-3);  // radians; float depth rounding only
}

// Box in front of a wall, projector at +7.5 cm along camera x: the shadow falls on the wall to the
// LEFT of the box (smaller u), with width b (Z_wall / Z_front - 1) on the wall, and not on the right.
TEST(KinectModelTest, ProjectorShadowFallsOnTheCorrectSide) {
  const Mesh box = procedural::MakeBox(0.3, 0.3, 0.2);
  const Mesh wall = procedural::MakePlane(10, 10);
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  const RenderedView clean = CleanView({{&box, KinectTranslation(0, 0, 1.0)}, {&wall, KinectTranslation(0, 0, 2.0)}}, K);
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    KinectNoiseParams p = WithEngine(KinectNoiseParams(), engine);
    p.lateral_noise = p.axial_noise = p.quantize_disparity = false;
    const auto out = ApplyKinectNoise(clean, p, 9);
    ASSERT_TRUE(out.ok());
    const int v = 240;
    // Box silhouette: front face at z = 0.9, x in [-0.15, 0.15] -> u = 319.5 -/+ 87.5.
    int left = 0, right = 0, on_box = 0;
    for (int u = 0; u < K.width; ++u) {
      const bool dropped = clean.depth.at(u, v) > 0 && out->depth.at(u, v) == 0;
      if (!dropped) continue;
      if (clean.mask.at(u, v) == 1) ++on_box;
      else if (u < 320) ++left;
      else ++right;
    }
    const double width_m = 0.075 * (2.0 / 0.9 - 1.0);  // on the wall
    const double width_px = K.fx * width_m / 2.0;       // ~24 px
    EXPECT_NEAR(left, width_px, 2.0);
    EXPECT_EQ(right, 0);
    EXPECT_EQ(on_box, 0);
    std::printf("[ measured ] %s: shadow width %d px left of the box (analytic %.1f px), %d px right\n",
                EngineName(engine), left, width_px, right);
    // The shadowed pixels are adjacent to the box's left edge.
    const int u_edge = static_cast<int>(std::ceil(K.cx - K.fx * 0.15 / 0.9));
    EXPECT_EQ(out->depth.at(u_edge - 2, v), 0.0f);
    EXPECT_GT(out->depth.at(u_edge - 30, v), 0.0f);
    // Flipping the projector side flips the shadow.
    p.projector_offset_x_m = -0.075;
    const auto flipped = ApplyKinectNoise(clean, p, 9);
    int left2 = 0, right2 = 0;
    for (int u = 0; u < K.width; ++u) {
      if (!(clean.depth.at(u, v) > 0 && flipped->depth.at(u, v) == 0)) continue;
      (u < 320 ? left2 : right2)++;
    }
    EXPECT_EQ(left2, 0);
    EXPECT_NEAR(right2, width_px, 2.0);
  }
}

TEST(KinectModelTest, DeterministicForASeedAndSeedsDiffer) {
  const Mesh sphere = procedural::MakeIcosphere(0.3, 4);
  const Mesh wall = procedural::MakePlane(10, 10);
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(320, 240);
  const RenderedView clean = CleanView({{&sphere, KinectTranslation(0.1, 0, 1.2)}, {&wall, KinectTranslation(0, 0, 2.5)}}, K);
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    const KinectNoiseParams p = WithEngine(KinectNoiseParams(), engine);
    const auto a = ApplyKinectNoise(clean, p, 123);
    const auto b = ApplyKinectNoise(clean, p, 123);
    const auto c = ApplyKinectNoise(clean, p, 124);
    ASSERT_TRUE(a.ok() && b.ok() && c.ok());
    EXPECT_EQ(a->depth.data, b->depth.data);
    EXPECT_EQ(a->mask.data, b->mask.data);
    EXPECT_NE(a->depth.data, c->depth.data);
    // Dropped pixels carry no mask; kept ones the mask of their (jittered) source.
    for (size_t i = 0; i < a->depth.data.size(); ++i) {
      if (a->depth.data[i] == 0) EXPECT_EQ(a->mask.data[i], 0);
      else EXPECT_NE(a->mask.data[i], 0);
    }
  }
}

TEST(KinectModelTest, IsotropicGaussianMode) {
  const CameraIntrinsics K = CameraIntrinsics::KinectV1();
  const RenderedView clean = PlaneAt(1.0, K);
  for (auto engine : kEngines) {
    SCOPED_TRACE(EngineName(engine));
    KinectNoiseParams p = WithEngine(KinectNoiseParams(), engine);
    p.mode = KinectNoiseParams::Mode::kIsotropicGaussian;
    for (double sigma_mm : {0.5, 5.0}) {
      p.gaussian_sigma_mm = sigma_mm;
      const auto out = ApplyKinectNoise(clean, p, 2);
      ASSERT_TRUE(out.ok());
      const Stats st = Residuals(clean, *out);
      EXPECT_EQ(st.n, K.width * K.height);  // no dropouts
      // n = 307200: the mean's standard error is sigma / 554, the sd's sigma / 784.
      EXPECT_NEAR(st.mean, 0.0, 0.01 * sigma_mm * 1e-3);
      EXPECT_NEAR(st.sd, sigma_mm * 1e-3, 0.03 * sigma_mm * 1e-3);
      const auto again = ApplyKinectNoise(clean, p, 2), other = ApplyKinectNoise(clean, p, 3);
      ASSERT_TRUE(again.ok() && other.ok());
      EXPECT_EQ(out->depth.data, again->depth.data);
      EXPECT_NE(out->depth.data, other->depth.data);
      EXPECT_EQ(out->mask.data, clean.mask.data);
    }
  }
  std::vector<Eigen::Vector3f> pts(20000, Eigen::Vector3f(0.1f, 0.2f, 1.0f));
  AddIsotropicNoise(pts, 0.002, 4);
  Eigen::Vector3d s2 = Eigen::Vector3d::Zero();
  for (const auto& q : pts) s2 += (q - Eigen::Vector3f(0.1f, 0.2f, 1.0f)).cast<double>().cwiseAbs2();
  const Eigen::Vector3d sd = (s2 / pts.size()).cwiseSqrt();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sd[c], 0.002, 0.0001);
}

}  // namespace
}  // namespace perceptbench
