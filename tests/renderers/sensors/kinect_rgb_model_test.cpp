#include "renderers/sensors/kinect_rgb_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace perceptbench {
namespace {

// Mean and variance (bytes) of channel c over the pixels whose CFA colour is `cfa` (-1: all pixels),
// away from the image border.
struct KinectRgbStats {
  double mean = 0, var = 0;
};
KinectRgbStats KinectRgbChannelStats(const RgbImage& img, const KinectRgbParams& p, int c, int cfa) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 1; v + 1 < img.height; ++v) {
    for (int u = 1; u + 1 < img.width; ++u) {
      if (cfa >= 0 && BayerColour(p.pattern, u, v) != cfa) continue;
      const double x = img.at(u, v, c);
      sum += x;
      sum2 += x * x;
      ++n;
    }
  }
  const double mean = sum / n;
  return {mean, sum2 / n - mean * mean};
}

// Variance in bytes^2 of one sample of full-scale signal x with gain g: g x / W + g^2 (r / W)^2, scaled
// by 255^2, plus the byte rounding's 1/12.
double KinectRgbExpectedVar(double x, double g, const KinectRgbParams& p, double averaged) {
  const double read = p.read_noise_e / p.full_well_e;
  return (g * x / p.full_well_e + g * g * read * read) * 255.0 * 255.0 / averaged + 1.0 / 12.0;
}

TEST(KinectRgbModelTest, BayerTilesFollowTheirNames) {
  using P = KinectRgbParams::BayerPattern;
  EXPECT_EQ(BayerColour(P::kGrbg, 0, 0), 1);
  EXPECT_EQ(BayerColour(P::kGrbg, 1, 0), 0);
  EXPECT_EQ(BayerColour(P::kGrbg, 0, 1), 2);
  EXPECT_EQ(BayerColour(P::kGrbg, 3, 5), 1);
  EXPECT_EQ(BayerColour(P::kRggb, 2, 2), 0);
  EXPECT_EQ(BayerColour(P::kBggr, 1, 1), 0);
  EXPECT_EQ(BayerColour(P::kGbrg, 1, 0), 2);
}

TEST(KinectRgbModelTest, FlatImageNoiseHasTheShotPlusReadMeanAndVariance) {
  KinectRgbParams p;
  p.demosaic = false;
  p.full_well_e = 2000;
  p.read_noise_e = 20;
  const RgbImage flat(300, 300, 3, 128);
  auto out = ApplyKinectRgbNoise(flat, p, 7);
  ASSERT_TRUE(out.ok()) << out.status().message();
  const double x = 128 / 255.0;
  for (int c = 0; c < 3; ++c) {
    const KinectRgbStats s = KinectRgbChannelStats(*out, p, c, -1);
    const double expected = KinectRgbExpectedVar(x, 1.0, p, 1);
    EXPECT_NEAR(s.mean, 128.0, 0.1) << "channel " << c;
    EXPECT_NEAR(s.var, expected, 0.05 * expected) << "channel " << c << ", expected " << expected;
  }
}

TEST(KinectRgbModelTest, DemosaicedChannelsAverageTheirNeighboursNoise) {
  KinectRgbParams p;  // GRBG
  p.full_well_e = 2000;
  p.read_noise_e = 20;
  const RgbImage flat(400, 400, 3, 128);
  auto out = ApplyKinectRgbNoise(flat, p, 11);
  ASSERT_TRUE(out.ok());
  const double x = 128 / 255.0;
  // At a red pixel: red sampled (1), green from 4 edge neighbours, blue from 4 diagonals.
  // At a green pixel: green sampled, red and blue from 2 neighbours each.
  const struct {
    int cfa, c;
    double averaged;
  } cases[] = {{0, 0, 1}, {0, 1, 4}, {0, 2, 4}, {1, 1, 1}, {1, 0, 2}, {1, 2, 2}, {2, 2, 1}, {2, 0, 4}};
  for (const auto& k : cases) {
    const KinectRgbStats s = KinectRgbChannelStats(*out, p, k.c, k.cfa);
    const double expected = KinectRgbExpectedVar(x, 1.0, p, k.averaged);
    EXPECT_NEAR(s.mean, 128.0, 0.1);
    EXPECT_NEAR(s.var, expected, 0.08 * expected) << "cfa " << k.cfa << " channel " << k.c;
  }
}

TEST(KinectRgbModelTest, DemosaicingOfAKnownBayerPatternIsBilinear) {
  KinectRgbParams p;  // GRBG, noise off
  p.full_well_e = 0;
  // Channel c of pixel (u, v) = 10 (c + 1) + 4 u + 8 v: planes, which bilinear interpolation keeps in
  // the interior; at the border the mean over the neighbours inside the image.
  RgbImage img(6, 6, 3);
  for (int v = 0; v < 6; ++v) {
    for (int u = 0; u < 6; ++u) {
      for (int c = 0; c < 3; ++c) img.at(u, v, c) = uint8_t(10 * (c + 1) + 4 * u + 8 * v);
    }
  }
  auto out = ApplyKinectRgbNoise(img, p, 1);
  ASSERT_TRUE(out.ok());
  for (int v = 1; v < 5; ++v) {
    for (int u = 1; u < 5; ++u) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(out->at(u, v, c), img.at(u, v, c)) << u << "," << v << " c" << c;
    }
  }
  // Corner (0, 0) is green: red from (1, 0) only, blue from (0, 1) only.
  EXPECT_EQ(out->at(0, 0, 1), img.at(0, 0, 1));
  EXPECT_EQ(out->at(0, 0, 0), img.at(1, 0, 0));
  EXPECT_EQ(out->at(0, 0, 2), img.at(0, 1, 2));
  // Corner (5, 0) is red: green from (4, 0) and (5, 1); blue from (4, 1).
  EXPECT_EQ(out->at(5, 0, 1), (img.at(4, 0, 1) + img.at(5, 1, 1)) / 2);
  EXPECT_EQ(out->at(5, 0, 2), img.at(4, 1, 2));
  // A different sample per pixel: the red pixel (1, 0) keeps only its own red.
  RgbImage dots(4, 4, 3, 0);
  dots.at(1, 0, 0) = 200;
  auto spread = ApplyKinectRgbNoise(dots, p, 1);
  ASSERT_TRUE(spread.ok());
  EXPECT_EQ(spread->at(1, 0, 0), 200);
  EXPECT_EQ(spread->at(0, 0, 0), 200) << "green (0, 0) has one red neighbour";
  EXPECT_EQ(spread->at(1, 1, 0), 100) << "green (1, 1): red (1, 0) and (1, 2)";
  EXPECT_EQ(spread->at(0, 1, 0), 100) << "blue (0, 1): red diagonals (1, 0) and (1, 2)";
  EXPECT_EQ(spread->at(2, 1, 0), 50) << "blue (2, 1): red diagonals (1, 0), (3, 0), (1, 2), (3, 2)";
}

TEST(KinectRgbModelTest, WhiteBalanceGainsScaleTheNoiseAndSetTheSaturation) {
  KinectRgbParams p;
  p.demosaic = false;
  p.full_well_e = 2000;
  p.read_noise_e = 20;
  p.wb_gain_r = 2.0;
  p.wb_gain_b = 0.5;
  const RgbImage flat(300, 300, 3, 100);
  auto out = ApplyKinectRgbNoise(flat, p, 3);
  ASSERT_TRUE(out.ok());
  const double x = 100 / 255.0, gains[3] = {2.0, 1.0, 0.5};
  for (int c = 0; c < 3; ++c) {
    const KinectRgbStats s = KinectRgbChannelStats(*out, p, c, -1);
    const double expected = KinectRgbExpectedVar(x, gains[c], p, 1);
    EXPECT_NEAR(s.mean, 100.0, 0.1) << "channel " << c;
    EXPECT_NEAR(s.var, expected, 0.05 * expected) << "channel " << c;
  }
  // Noise off: the gains cancel below saturation; the blue sensor (gain 0.5) saturates at x = 0.5.
  p.full_well_e = 0;
  RgbImage ramp(256, 1, 3);
  for (int u = 0; u < 256; ++u) {
    for (int c = 0; c < 3; ++c) ramp.at(u, 0, c) = uint8_t(u);
  }
  auto clean = ApplyKinectRgbNoise(ramp, p, 3);
  ASSERT_TRUE(clean.ok());
  for (int u = 0; u < 256; ++u) {
    EXPECT_EQ(clean->at(u, 0, 0), u);
    EXPECT_EQ(clean->at(u, 0, 1), u);
    EXPECT_EQ(clean->at(u, 0, 2), std::min(u, 128)) << "round(255 * 0.5) = 128";
  }
}

TEST(KinectRgbModelTest, SameSeedSameImageAndBadParamsNameTheField) {
  const RgbImage flat(32, 32, 3, 90);
  auto a = ApplyKinectRgbNoise(flat, {}, 5), b = ApplyKinectRgbNoise(flat, {}, 5), c = ApplyKinectRgbNoise(flat, {}, 6);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->data, b->data);
  EXPECT_NE(a->data, c->data);
  KinectRgbParams p;
  p.wb_gain_b = 0;
  EXPECT_NE(p.Validate().message().find("wb_gain_b"), std::string::npos);
  p = {};
  p.full_well_e = 5;
  EXPECT_NE(p.Validate().message().find("full_well_e"), std::string::npos);
  EXPECT_FALSE(ApplyKinectRgbNoise(RgbImage(4, 4, 1), {}, 1).ok());
}

}  // namespace
}  // namespace perceptbench
