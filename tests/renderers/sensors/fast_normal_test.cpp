// The fast normal engine (renderers/sensors/fast_normal.h) and the Kinect model's draws with it:
// the moments of N(0, 1) within 4 standard errors, and the model's axial sigma with either engine.
#include "renderers/sensors/fast_normal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "datasets/procedural/primitives.h"
#include "datasets/raycast/ray_caster.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench {
namespace {

// Sample moments of n draws and the fractions beyond 1 and beyond the ziggurat's tail edge R.
struct FnMoments {
  double mean = 0, sd = 0, kurtosis = 0, beyond1 = 0, beyond_r = 0;
  int n = 0;
};
FnMoments FnMomentsOf(const std::vector<double>& x) {
  FnMoments m;
  m.n = static_cast<int>(x.size());
  double s = 0;
  for (double v : x) s += v;
  m.mean = s / m.n;
  double s2 = 0, s4 = 0;
  for (double v : x) {
    const double d = v - m.mean;
    s2 += d * d;
    s4 += d * d * d * d;
    m.beyond1 += std::abs(v) > 1.0;
    m.beyond_r += std::abs(v) > 3.442619855899;
  }
  m.sd = std::sqrt(s2 / m.n);
  m.kurtosis = (s4 / m.n) / ((s2 / m.n) * (s2 / m.n));
  m.beyond1 /= m.n;
  m.beyond_r /= m.n;
  return m;
}

TEST(FastNormalRngTest, DeterministicForASeedAndSeedsDiffer) {
  FastNormalRng a(7), b(7), c(8);
  int same_c = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    same_c += x == c.Normal();
  }
  EXPECT_EQ(same_c, 0);
}

// 2e6 draws: mean, sd, kurtosis and two tail fractions of N(0, 1) within 4 standard errors
// (SE: 1/sqrt(n), 1/sqrt(2n), sqrt(24/n), sqrt(p(1-p)/n)).
TEST(FastNormalRngTest, DrawsHaveTheMomentsOfTheStandardNormal) {
  for (uint64_t seed : {1ull, 0x9e3779b97f4a7c15ull}) {
    FastNormalRng rng(seed);
    std::vector<double> x(2000000);
    for (double& v : x) v = rng.Normal();
    const FnMoments m = FnMomentsOf(x);
    const double n = m.n;
    EXPECT_NEAR(m.mean, 0.0, 4.0 / std::sqrt(n));
    EXPECT_NEAR(m.sd, 1.0, 4.0 / std::sqrt(2.0 * n));
    EXPECT_NEAR(m.kurtosis, 3.0, 4.0 * std::sqrt(24.0 / n));
    const double p1 = std::erfc(1.0 / std::sqrt(2.0));             // P(|x| > 1) = 0.3173
    const double pr = std::erfc(3.442619855899 / std::sqrt(2.0));  // P(|x| > R) = 5.8e-4: the tail path
    EXPECT_NEAR(m.beyond1, p1, 4.0 * std::sqrt(p1 * (1 - p1) / n));
    EXPECT_NEAR(m.beyond_r, pr, 4.0 * std::sqrt(pr * (1 - pr) / n));
    std::printf("[ measured ] seed %llu: mean %.5f sd %.5f kurtosis %.4f P(|x|>1) %.5f P(|x|>R) %.6f\n",
                static_cast<unsigned long long>(seed), m.mean, m.sd, m.kurtosis, m.beyond1, m.beyond_r);
  }
}

// The model's axial noise alone on a fronto-parallel wall at 2 m (640 x 480, ~300k returns): the
// residuals divided by the model's sigma_z(z, theta) per pixel have mean 0 and sd 1 within 4 standard
// errors, with each of the three engines; their draws differ.
TEST(FastNormalRngTest, KinectAxialNoiseHasTheModelsMomentsWithEitherEngine) {
  static const Mesh plane = procedural::MakePlane(40, 40);
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 2.0);
  auto rc = RayCaster::Build({{&plane, T}}, {1});
  ASSERT_TRUE(rc.ok());
  RayCastOptions opt;
  opt.normals = true;
  const RenderedView clean = RayCastView(*rc, CameraIntrinsics::KinectV1(), Pose::Identity(), opt);
  KinectNoiseParams p;
  p.range_cutoff = p.incidence_cutoff = p.projector_shadow = p.lateral_noise = p.quantize_disparity = false;
  const Image<float> theta = ComputeIncidenceAngles(clean, p.tear_relative_jump);
  std::vector<std::vector<float>> depths;
  for (auto g : {KinectNoiseParams::Generator::kMt19937_64, KinectNoiseParams::Generator::kXoshiroZiggurat,
                 KinectNoiseParams::Generator::kXoshiro128Lanes}) {
    p.generator = g;
    const auto noisy = ApplyKinectNoise(clean, p, 11);
    ASSERT_TRUE(noisy.ok()) << noisy.status().message();
    std::vector<double> r;
    for (size_t i = 0; i < clean.depth.data.size(); ++i) {
      const double z = clean.depth.data[i], zn = noisy->depth.data[i];
      if (!(z > 0) || !(zn > 0)) continue;
      r.push_back((zn - z) / KinectAxialSigma(z, std::max(0.0f, theta.data[i])));
    }
    ASSERT_GT(r.size(), 300000u);
    const FnMoments m = FnMomentsOf(r);
    EXPECT_NEAR(m.mean, 0.0, 4.0 / std::sqrt(double(m.n)));
    EXPECT_NEAR(m.sd, 1.0, 4.0 / std::sqrt(2.0 * m.n));
    std::printf("[ measured ] %s: standardised axial residual mean %.5f sd %.5f (n = %d)\n",
                EnumNames(g)[static_cast<size_t>(g)].second, m.mean,
                m.sd, m.n);
    depths.push_back(noisy->depth.data);
  }
  EXPECT_NE(depths[0], depths[1]);
  EXPECT_NE(depths[1], depths[2]);
}

}  // namespace
}  // namespace perceptbench
