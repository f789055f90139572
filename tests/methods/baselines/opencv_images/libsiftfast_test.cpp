// libsiftfast (paper p07's SIFT) against its relative cv::SIFT: both re-implement Lowe (2004), so on the same
// image most of libsiftfast's keypoints have a cv::SIFT keypoint at the same place and scale, and the two
// descriptors there are close. Also: OpenCV's conventions (angle in degrees, size = 2 sigma, descriptor 0-255),
// the same result from concurrent calls (the library's state is serialised), and a clear error where it is
// not built in.
#include "methods/baselines/opencv_images/libsiftfast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

LocalFeatureResult DetectWith(const std::string& name, const Sample& s) {
  auto m = testing::BuiltinRegistries().local_features.Create(name, json::object());
  EXPECT_TRUE(m.ok()) << m.status().message();
  return m.ok() ? m.value()->Detect(s) : LocalFeatureResult{};
}

TEST(LibSiftFastTest, UnavailableIsAClearErrorAtCreation) {
  if (LibSiftFastAvailable()) {
    EXPECT_TRUE(CreateLibSiftFast(json::object()).ok());
    return;
  }
  const auto m = CreateLibSiftFast(json::object());
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("libotbsiftfast"), std::string::npos) << m.status().message();
}

TEST(LibSiftFastTest, AgreesWithOpenCvSiftOnTheSameImage) {
  if (!LibSiftFastAvailable()) GTEST_SKIP() << "built without libsiftfast (libotbsiftfast-8.1-1)";
  const Sample image = testing::ArtworkImageSample("artwork", 31, 320, 240);
  const LocalFeatureResult fast = DetectWith("libsiftfast", image);
  const LocalFeatureResult cv = DetectWith("opencv_sift", image);
  ASSERT_TRUE(fast.status.ok()) << fast.status.message();
  ASSERT_TRUE(cv.status.ok()) << cv.status.message();
  const LocalFeatures& a = *fast.features;
  const LocalFeatures& b = *cv.features;
  ASSERT_GE(a.size(), 50u);
  ASSERT_EQ(a.dims, 128);
  int matched = 0, close_descriptors = 0, same_angle = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Keypoint& k = a.keypoints[i];
    EXPECT_GE(k.angle_deg, 0.0f);
    EXPECT_LT(k.angle_deg, 360.0f);
    for (int d = 0; d < 128; ++d) {
      const float v = a.float_rows[i * 128 + d];
      ASSERT_TRUE(v >= 0.0f && v <= 255.0f && v == std::round(v)) << v;
    }
    // cv::SIFT keypoints at the same place and scale (within 1.5 px, sizes within 25 %); a place may hold one
    // keypoint per dominant orientation, so the closest descriptor among them is compared.
    double best = -1, best_norm = 0, best_angle = 0;
    for (size_t j = 0; j < b.size(); ++j) {
      const Keypoint& o = b.keypoints[j];
      if (std::hypot(k.u - o.u, k.v - o.v) > 1.5f || std::abs(k.scale_px - o.scale_px) > 0.25f * o.scale_px) continue;
      double dist = 0, norm = 0;
      for (int d = 0; d < 128; ++d) {
        const double x = a.float_rows[i * 128 + d], y = b.float_rows[j * 128 + d];
        dist += (x - y) * (x - y);
        norm += y * y;
      }
      if (best < 0 || dist < best) best = dist, best_norm = norm, best_angle = o.angle_deg;
    }
    if (best < 0) continue;
    ++matched;
    close_descriptors += std::sqrt(best) < 0.5 * std::sqrt(best_norm);
    const double turn = std::abs(std::remainder(k.angle_deg - best_angle, 360.0));
    same_angle += turn < 10.0;
  }
  // Half of the keypoints at least: both follow Lowe, with other interpolation and thresholds at the margins.
  EXPECT_GE(matched, int(a.size()) / 2) << matched << " of " << a.size();
  EXPECT_GE(close_descriptors, matched * 3 / 4) << close_descriptors << " of " << matched;
  EXPECT_GE(same_angle, matched * 3 / 4) << same_angle << " of " << matched << ": the angle convention";
}

TEST(LibSiftFastTest, ConcurrentCallsGiveTheSameFeatures) {
  if (!LibSiftFastAvailable()) GTEST_SKIP() << "built without libsiftfast (libotbsiftfast-8.1-1)";
  auto m = testing::BuiltinRegistries().local_features.Create("libsiftfast", json::object());
  ASSERT_TRUE(m.ok());
  std::vector<Sample> images;
  for (int i = 0; i < 4; ++i) images.push_back(testing::ArtworkImageSample("a" + std::to_string(i), 40 + i, 160, 120));
  std::vector<LocalFeatureResult> sequential;
  for (const Sample& s : images) sequential.push_back(m.value()->Detect(s));
  const std::vector<LocalFeatureResult> parallel = testing::CallOnTwoThreads<LocalFeatureResult>(
      images.size(), [&](size_t i) { return m.value()->Detect(images[i]); });
  for (size_t i = 0; i < images.size(); ++i) {
    ASSERT_TRUE(parallel[i].status.ok());
    EXPECT_EQ(parallel[i].features->float_rows, sequential[i].features->float_rows) << images[i].id;
    EXPECT_EQ(parallel[i].features->size(), sequential[i].features->size());
  }
}

}  // namespace
}  // namespace perceptbench
