#include "renderers/sensors/camera_effects.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace perceptbench {
namespace {

RgbImage Flat(int w, int h, uint8_t value) { return RgbImage(w, h, 3, value); }

// A black image with one white pixel at (u, v).
RgbImage Impulse(int w, int h, int u, int v) {
  RgbImage img(w, h, 3, 0);
  for (int c = 0; c < 3; ++c) img.at(u, v, c) = 255;
  return img;
}

TEST(CameraEffectsTest, DefaultParamsReturnTheInputBytes) {
  RgbImage img(64, 48, 3);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = uint8_t(i * 37 % 256);
  auto out = ApplyCameraEffects(img, {}, 1);
  ASSERT_TRUE(out.ok()) << out.status().message();
  EXPECT_EQ(out->data, img.data);
}

TEST(CameraEffectsTest, ExposureAndGammaFollowTheirFormula) {
  RgbImage img(256, 1, 3);
  for (int u = 0; u < 256; ++u) {
    for (int c = 0; c < 3; ++c) img.at(u, 0, c) = uint8_t(u);
  }
  CameraEffectsParams p;
  p.exposure_ev = 0.5;
  p.gamma = 2.2;
  auto out = ApplyCameraEffects(img, p, 1);
  ASSERT_TRUE(out.ok());
  for (int u = 0; u < 256; ++u) {
    const double x = std::min(1.0, std::exp2(0.5) * u / 255.0);
    EXPECT_EQ(out->at(u, 0, 1), std::lround(255 * std::pow(x, 1 / 2.2))) << "input " << u;
  }
}

TEST(CameraEffectsTest, DefocusImpulseResponseIsThePillbox) {
  CameraEffectsParams p;
  p.defocus_radius_px = 3;
  auto out = ApplyCameraEffects(Impulse(31, 31, 15, 15), p, 1);
  ASSERT_TRUE(out.ok());
  int inside = 0;
  for (int v = -3; v <= 3; ++v) {
    for (int u = -3; u <= 3; ++u) inside += u * u + v * v <= 9;
  }
  EXPECT_EQ(inside, 29);  // pixel centres within 3 px
  for (int v = 0; v < 31; ++v) {
    for (int u = 0; u < 31; ++u) {
      const int du = u - 15, dv = v - 15;
      const long expected = du * du + dv * dv <= 9 ? std::lround(255.0 / inside) : 0;
      EXPECT_EQ(out->at(u, v, 0), expected) << u << "," << v;
    }
  }
}

TEST(CameraEffectsTest, MotionImpulseResponseIsASegmentOfTheGivenLength) {
  CameraEffectsParams p;
  p.motion_length_px = 5;
  for (double angle : {0.0, 90.0}) {
    p.motion_angle_deg = angle;
    auto out = ApplyCameraEffects(Impulse(21, 21, 10, 10), p, 1);
    ASSERT_TRUE(out.ok());
    int lit = 0;
    for (int v = 0; v < 21; ++v) {
      for (int u = 0; u < 21; ++u) {
        if (out->at(u, v, 0) == 0) continue;
        ++lit;
        EXPECT_EQ(out->at(u, v, 0), 51) << "255 / 5";
        EXPECT_EQ(angle == 0 ? v : u, 10) << "along the motion direction only";
      }
    }
    EXPECT_EQ(lit, 5);
  }
  // A diagonal segment: unit sum, centred, second moment along the direction ~ L^2 / 12.
  const Image<float> k = MotionKernel(9, 30);
  double sum = 0, mu = 0, mv = 0, m2 = 0;
  const double du = std::cos(M_PI / 6), dv = std::sin(M_PI / 6);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double w = k.at(u, v), x = u - k.width / 2, y = v - k.height / 2, t = x * du + y * dv;
      sum += w, mu += w * x, mv += w * y, m2 += w * t * t;
    }
  }
  EXPECT_NEAR(sum, 1, 1e-5);
  EXPECT_NEAR(mu, 0, 1e-5);
  EXPECT_NEAR(mv, 0, 1e-5);
  EXPECT_NEAR(m2, 81.0 / 12, 0.5);
}

TEST(CameraEffectsTest, SensorNoiseVarianceIsPoissonGaussian) {
  CameraEffectsParams p;
  p.full_well_e = 1000;
  p.read_noise = 0.01;
  auto out = ApplyCameraEffects(Flat(200, 200, 128), p, 42);
  auto again = ApplyCameraEffects(Flat(200, 200, 128), p, 42);
  auto other = ApplyCameraEffects(Flat(200, 200, 128), p, 43);
  ASSERT_TRUE(out.ok() && again.ok() && other.ok());
  EXPECT_EQ(out->data, again->data) << "deterministic for a seed";
  EXPECT_NE(out->data, other->data);
  double mean = 0, var = 0;
  for (uint8_t b : out->data) mean += b / 255.0;
  mean /= out->data.size();
  for (uint8_t b : out->data) var += (b / 255.0 - mean) * (b / 255.0 - mean);
  var /= out->data.size();
  const double x = 128 / 255.0;
  const double expected = x / 1000 + 0.01 * 0.01 + 1.0 / (12 * 255.0 * 255.0);  // + 8-bit quantisation
  EXPECT_NEAR(mean, x, 0.001);
  EXPECT_NEAR(var / expected, 1.0, 0.03) << "variance " << var << " vs " << expected;
}

TEST(CameraEffectsTest, JpegIsOpenCvsRoundTripAndLosesMoreAtLowQuality) {
  RgbImage img(96, 64, 3);  // smooth shading with a mild tint, as a photo of a product
  for (int v = 0; v < 64; ++v) {
    for (int u = 0; u < 96; ++u) {
      const double shade = 128 + 60 * std::sin(u / 9.0) * std::cos(v / 7.0);
      for (int c = 0; c < 3; ++c) img.at(u, v, c) = uint8_t(std::lround(shade * (0.8 + 0.1 * c)));
    }
  }
  auto psnr = [&](const RgbImage& a) {
    double se = 0;
    for (size_t i = 0; i < a.data.size(); ++i) se += std::pow(double(a.data[i]) - img.data[i], 2);
    return 10 * std::log10(255.0 * 255.0 / (se / a.data.size()));
  };
  CameraEffectsParams p;
  p.jpeg_quality = 20;
  auto low = ApplyCameraEffects(img, p, 1);
  p.jpeg_quality = 95;
  auto high = ApplyCameraEffects(img, p, 1);
  ASSERT_TRUE(low.ok() && high.ok());
  EXPECT_GT(psnr(*high), psnr(*low) + 5);
  EXPECT_GT(psnr(*high), 30);
  // Same bytes as encoding with OpenCV directly (BGR order).
  cv::Mat rgb(64, 96, CV_8UC3, img.data.data()), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  ASSERT_TRUE(cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, 95}));
  cv::Mat back = cv::imdecode(bytes, cv::IMREAD_COLOR);
  cv::cvtColor(back, back, cv::COLOR_BGR2RGB);
  EXPECT_EQ(std::vector<uint8_t>(back.data, back.data + back.total() * 3), high->data);
}

TEST(CameraEffectsTest, BadParamsNameTheField) {
  CameraEffectsParams p;
  p.gamma = 0;
  auto r = ApplyCameraEffects(Flat(8, 8, 1), p, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("gamma"), std::string::npos) << r.status().message();
  p = {};
  p.jpeg_quality = 101;
  EXPECT_NE(p.Validate().message().find("jpeg_quality"), std::string::npos);
  EXPECT_FALSE(ApplyCameraEffects(RgbImage(4, 4, 1), {}, 1).ok()) << "one channel";
}

}  // namespace
}  // namespace perceptbench
