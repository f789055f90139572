// The lanes engine's draws (renderers/sensors/kinect_model_simd.h, LaneNormals): the moments and
// tail fractions of N(0, 1) within 4 standard errors, the same draws for a seed, other draws for
// another; and its AVX-512, AVX2 and baseline (SSE2) code give the same bits. The model's statistics with
// this engine are kinect_model_test's (run for all engines).
#include "renderers/sensors/kinect_model_simd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "datasets/procedural/primitives.h"
#include "datasets/raycast/ray_caster.h"

namespace perceptbench {
namespace {

std::vector<float> LaneDraws(uint64_t seed, size_t n) {
  std::vector<float> x(kinect_simd::LaneNormals::RoundUp(n));
  kinect_simd::LaneNormals(seed).Fill(x.data(), n);
  x.resize(n);
  return x;
}

TEST(LaneNormalsTest, MomentsAndTailsAreStandardNormal) {
  const size_t n = 2000000;
  const std::vector<float> x = LaneDraws(7, n);
  double s = 0, s2 = 0, s4 = 0, beyond1 = 0, beyond2 = 0, beyond3 = 0, positive = 0;
  for (float v : x) {
    s += v;
    s2 += double(v) * v;
    s4 += double(v) * v * v * v;
    beyond1 += std::abs(v) > 1.0f;
    beyond2 += std::abs(v) > 2.0f;
    beyond3 += std::abs(v) > 3.0f;
    positive += v > 0.0f;
  }
  const double mean = s / n, var = s2 / n - mean * mean, kurtosis = (s4 / n) / (var * var);
  // Standard errors: mean 1/sqrt(n), variance sqrt(2/n), kurtosis sqrt(96/n), a fraction p: sqrt(p(1-p)/n).
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(double(n)));
  EXPECT_NEAR(var, 1.0, 4.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(kurtosis, 3.0, 4.0 * std::sqrt(96.0 / n));
  auto expect_fraction = [&](double count, double p) {
    EXPECT_NEAR(count / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
  };
  expect_fraction(beyond1, 0.317310507863);  // 2 (1 - Phi(k))
  expect_fraction(beyond2, 0.045500263896);
  expect_fraction(beyond3, 0.002699796063);
  expect_fraction(positive, 0.5);
  std::printf("[ measured ] lanes: mean %.5f var %.5f kurtosis %.4f P(|x|>1,2,3) %.5f %.5f %.6f\n", mean, var,
              kurtosis, beyond1 / n, beyond2 / n, beyond3 / n);
}

TEST(LaneNormalsTest, SameDrawsForASeedOtherDrawsForAnother) {
  const std::vector<float> a = LaneDraws(11, 1000), b = LaneDraws(11, 1000), c = LaneDraws(12, 1000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // Consecutive draws of one generator (odd counts, so blocks are cut) are not repeats of the first.
  kinect_simd::LaneNormals g(11);
  std::vector<float> first(kinect_simd::LaneNormals::RoundUp(7)), second(first.size());
  g.Fill(first.data(), 7);
  g.Fill(second.data(), 7);
  EXPECT_NE(first, second);
  EXPECT_EQ(std::vector<float>(first.begin(), first.begin() + 7), std::vector<float>(a.begin(), a.begin() + 7));
}

// The instruction sets besides the baseline that this CPU runs (the widest is BestIsa()).
std::vector<kinect_simd::Isa> WiderIsas() {
  std::vector<kinect_simd::Isa> isas;
  if (kinect_simd::BestIsa() == kinect_simd::Isa::kAvx512) isas.push_back(kinect_simd::Isa::kAvx512);
  if (kinect_simd::BestIsa() != kinect_simd::Isa::kBaseline) isas.push_back(kinect_simd::Isa::kAvx2);
  return isas;
}

TEST(LaneNormalsTest, WiderIsasGiveTheBaselinesDraws) {
  if (WiderIsas().empty()) GTEST_SKIP() << "this CPU has no AVX2";
  const size_t n = 100001;
  std::vector<float> base(kinect_simd::LaneNormals::RoundUp(n)), wide(base.size());
  kinect_simd::LaneNormals(5).Fill(base.data(), n, kinect_simd::Isa::kBaseline);
  for (kinect_simd::Isa isa : WiderIsas()) {
    SCOPED_TRACE(int(isa));
    kinect_simd::LaneNormals(5).Fill(wide.data(), n, isa);
    EXPECT_EQ(wide, base);
  }
}

Pose LanesSceneTranslation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// The model's passes (shadow, incidence from normals and from depth gradients, dropouts, lateral
// resampling, axial noise, quantisation, mask and normals) give the same bits in every instruction set,
// on a sphere before a wall and a tilted plane (edges, grazing incidence, shadows), for parameter sets
// that switch stages off or on.
TEST(KinectLanesStagesTest, WiderIsasGiveTheBaselinesBits) {
  if (WiderIsas().empty()) GTEST_SKIP() << "this CPU has no AVX2";
  const Mesh sphere = procedural::MakeIcosphere(0.3, 4);
  const Mesh wall = procedural::MakePlane(10, 10);
  const Mesh plane = procedural::MakePlane(2, 2);
  Pose tilted = LanesSceneTranslation(-0.6, 0, 1.8);
  tilted.rotate(Eigen::AngleAxisd(1.3, Eigen::Vector3d::UnitY()));
  const std::vector<std::pair<const Mesh*, Pose>> items = {
      {&sphere, LanesSceneTranslation(0.1, 0, 1.2)}, {&wall, LanesSceneTranslation(0, 0, 2.5)}, {&plane, tilted}};
  auto rc = RayCaster::Build(items, {1, 2, 3});
  ASSERT_TRUE(rc.ok()) << rc.status().message();
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(320, 240);
  std::vector<KinectNoiseParams> params(4);
  params[1].registered_to_rgb = true;
  params[2].quantize_disparity = false;
  params[3].lateral_noise = false;
  for (bool normals : {true, false}) {
    RayCastOptions opt;
    opt.normals = normals;
    const RenderedView clean = RayCastView(*rc, K, Pose::Identity(), opt);
    for (size_t k = 0; k < params.size(); ++k) {
      for (uint64_t seed : {1, 2}) {
        SCOPED_TRACE(::testing::Message() << "normals " << normals << ", params " << k << ", seed " << seed);
        RenderedView a = clean;
        kinect_simd::StructuredLightStages(clean, params[k], seed, &a, kinect_simd::Isa::kBaseline);
        for (kinect_simd::Isa isa : WiderIsas()) {
          SCOPED_TRACE(int(isa));
          RenderedView b = clean;
          kinect_simd::StructuredLightStages(clean, params[k], seed, &b, isa);
          EXPECT_EQ(b.depth.data, a.depth.data);
          EXPECT_EQ(b.mask.data, a.mask.data);
          EXPECT_EQ(b.normals.data, a.normals.data);
        }
        // The noise ran: some returns dropped, most kept and moved.
        size_t kept = 0, dropped = 0, moved = 0;
        for (size_t i = 0; i < a.depth.data.size(); ++i) {
          if (clean.depth.data[i] <= 0) continue;
          (a.depth.data[i] > 0 ? kept : dropped) += 1;
          moved += a.depth.data[i] > 0 && a.depth.data[i] != clean.depth.data[i];
        }
        EXPECT_GT(dropped, 100u);
        EXPECT_GT(kept, 2 * dropped);
        EXPECT_GT(moved, kept / 2);
      }
    }
  }
}

}  // namespace
}  // namespace perceptbench
