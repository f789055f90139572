// Conformance suite of the local-features family: the same checks over every registered
// LocalFeatureDetector. A method registered in RegisterBuiltinMethods is picked up without edits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "experiments/evaluators/keypoint_metrics.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

std::vector<std::string> LocalFeatureNames() { return testing::BuiltinRegistries().local_features.Names(); }

void ExpectSameFeatures(const LocalFeatureResult& a, const LocalFeatureResult& b, const std::string& what) {
  ASSERT_EQ(a.status.code(), b.status.code()) << what;
  ASSERT_EQ(a.features == nullptr, b.features == nullptr) << what;
  if (a.features == nullptr) return;
  ASSERT_EQ(a.features->size(), b.features->size()) << what;
  for (size_t i = 0; i < a.features->size(); ++i) {
    EXPECT_EQ(a.features->keypoints[i].u, b.features->keypoints[i].u) << what << " keypoint " << i;
    EXPECT_EQ(a.features->keypoints[i].v, b.features->keypoints[i].v) << what << " keypoint " << i;
  }
  EXPECT_EQ(a.features->float_rows, b.features->float_rows) << what;
  EXPECT_EQ(a.features->binary_rows, b.features->binary_rows) << what;
}

std::vector<evaluators::ImagePoint> Positions(const LocalFeatures& f) {
  std::vector<evaluators::ImagePoint> points;
  for (const Keypoint& k : f.keypoints) points.push_back({k.u, k.v});
  return points;
}

class LocalFeatureConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<LocalFeatureDetector> Make(const json& params = json::object()) const {
    Result<std::unique_ptr<LocalFeatureDetector>> m = testing::BuiltinRegistries().local_features.Create(GetParam(), params);
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
  const Sample artwork_ = testing::ArtworkImageSample("artwork_7/view", 7, 320, 240);
};

TEST_P(LocalFeatureConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(testing::BuiltinRegistries().local_features, GetParam());
  auto m = Make();
  ASSERT_NE(m, nullptr);
  EXPECT_GT(m->dims(), 0);
}

TEST_P(LocalFeatureConformanceTest, FindsConsistentFeaturesOnLabelArtwork) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const LocalFeatureResult r = m->Detect(artwork_);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_NE(r.features, nullptr);
  const LocalFeatures& f = *r.features;
  EXPECT_TRUE(f.Validate().ok()) << f.Validate().message();
  EXPECT_GE(f.size(), 50u) << "rich label artwork has many corners and blobs";
  EXPECT_EQ(f.element, m->element());
  EXPECT_EQ(f.dims, m->dims());
  for (const Keypoint& k : f.keypoints) {
    EXPECT_TRUE(k.u >= -0.5f && k.u <= 319.5f && k.v >= -0.5f && k.v <= 239.5f) << k.u << ", " << k.v;
    EXPECT_GT(k.scale_px, 0.0f);
    EXPECT_TRUE(std::isnan(k.z)) << "no depth given, so no 3D position";
  }
  EXPECT_FALSE(r.times.stages.empty());
}

TEST_P(LocalFeatureConformanceTest, DepthAndIntrinsicsGiveCameraFramePositions) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  Sample s = artwork_;
  s.depth = DepthImage(320, 240, 1, 1.25f);
  CameraIntrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = k.fy = 300.0;
  k.cx = 159.5;
  k.cy = 119.5;
  s.intrinsics = k;
  const LocalFeatureResult r = m->Detect(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_FALSE(r.features->empty());
  for (const Keypoint& p : r.features->keypoints) {
    EXPECT_FLOAT_EQ(p.z, 1.25f);
    EXPECT_NEAR(p.x, (p.u - 159.5) * 1.25 / 300.0, 1e-5);
    EXPECT_NEAR(p.y, (p.v - 119.5) * 1.25 / 300.0, 1e-5);
  }
}

TEST_P(LocalFeatureConformanceTest, KeypointsRepeatUnderASimilarityWarp) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const testing::ImageWarp warp{20.0, 0.85, 0.9};
  Sample warped = artwork_;
  warped.id = "artwork_7/warped";
  warped.rgb = testing::WarpedImage(artwork_.rgb, warp);
  const LocalFeatureResult a = m->Detect(artwork_);
  const LocalFeatureResult b = m->Detect(warped);
  ASSERT_TRUE(a.status.ok() && b.status.ok());
  auto a_to_b = [&](const evaluators::ImagePoint& p) { return testing::WarpPoint(warp, 320, 240, false, p); };
  auto b_to_a = [&](const evaluators::ImagePoint& p) { return testing::WarpPoint(warp, 320, 240, true, p); };
  Result<evaluators::Repeatability> rep =
      evaluators::KeypointRepeatability(Positions(*a.features), Positions(*b.features), a_to_b, b_to_a);
  ASSERT_TRUE(rep.ok()) << rep.status().message();
  // Mikolajczyk et al. 2005 report 40-70% for the standard detectors at moderate rotation + zoom; 30%
  // separates a working detector from one whose positions are unrelated to the image (~1%).
  EXPECT_GT(rep->repeatability, 0.3) << rep->correspondences.size() << " of " << rep->num_common_a << " / "
                                     << rep->num_common_b;
}

TEST_P(LocalFeatureConformanceTest, IsDeterministicAndSafeToCallConcurrently) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  std::vector<Sample> samples;
  for (uint64_t seed = 20; seed < 24; ++seed) samples.push_back(testing::ArtworkImageSample("s", seed, 200, 160));
  std::vector<LocalFeatureResult> sequential;
  for (const Sample& s : samples) sequential.push_back(a->Detect(s));
  const std::vector<LocalFeatureResult> parallel =
      testing::CallOnTwoThreads<LocalFeatureResult>(samples.size(), [&](size_t i) { return a->Detect(samples[i]); });
  for (size_t i = 0; i < samples.size(); ++i) {
    ExpectSameFeatures(sequential[i], parallel[i], "concurrent " + std::to_string(i));
    ExpectSameFeatures(sequential[i], b->Detect(samples[i]), "other instance " + std::to_string(i));
  }
}

TEST_P(LocalFeatureConformanceTest, UnusableImagesGiveAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  std::vector<Sample> bad(4);
  bad[0].id = "no_image";
  bad[1].id = "tiny";
  bad[1].rgb = RgbImage(4, 4, 3, 100);
  bad[2].id = "two_channels";
  bad[2].rgb = Image<uint8_t>(64, 64, 2, 100);
  bad[3] = artwork_;
  bad[3].id = "depth_of_another_size";
  bad[3].depth = DepthImage(10, 10, 1, 1.0f);
  for (const Sample& s : bad) {
    const LocalFeatureResult r = m->Detect(s);
    EXPECT_FALSE(r.status.ok()) << s.id;
    EXPECT_EQ(r.features, nullptr) << s.id;
    EXPECT_NE(r.status.message().find(s.id), std::string::npos) << r.status.message();
  }
}

TEST_P(LocalFeatureConformanceTest, ABlankImageHasNoFeaturesAndIsNotAnError) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  Sample blank;
  blank.id = "blank";
  blank.rgb = RgbImage(96, 64, 3, 128);
  const LocalFeatureResult r = m->Detect(blank);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_NE(r.features, nullptr);
  EXPECT_TRUE(r.features->empty());
  EXPECT_TRUE(r.features->Validate().ok());
}

INSTANTIATE_TEST_SUITE_P(AllLocalFeatureMethods, LocalFeatureConformanceTest, ::testing::ValuesIn(LocalFeatureNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
