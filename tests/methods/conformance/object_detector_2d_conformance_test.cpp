// Conformance suite of the 2D detection family: the same checks over every registered
// ObjectDetector2d. A method registered in RegisterBuiltinMethods is picked up without edits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "experiments/evaluators/detection_metrics.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

std::vector<std::string> Detector2dNames() { return testing::BuiltinRegistries().detectors_2d.Names(); }

evaluators::Box2d AsBox2d(const ImageBox& b) { return {b.x_min, b.y_min, b.x_max, b.y_max}; }

void ExpectSameDetections(const DetectionResult& a, const DetectionResult& b, const std::string& what) {
  EXPECT_EQ(a.status.code(), b.status.code()) << what;
  ASSERT_EQ(a.detections.size(), b.detections.size()) << what;
  for (size_t i = 0; i < a.detections.size(); ++i) {
    EXPECT_EQ(a.detections[i].label, b.detections[i].label) << what << " " << i;
    EXPECT_EQ(a.detections[i].score, b.detections[i].score) << what << " " << i;
    EXPECT_EQ(a.detections[i].box.x_min, b.detections[i].box.x_min) << what << " " << i;
    EXPECT_EQ(a.detections[i].box.y_max, b.detections[i].box.y_max) << what << " " << i;
  }
}

// One object pasted into a scene at a known box.
struct PastedScene {
  Sample image;
  std::string label;
  evaluators::Box2d box;
};

class ObjectDetector2dConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<ObjectDetector2d> Make(const json& params = json::object()) const {
    Result<std::unique_ptr<ObjectDetector2d>> m = testing::BuiltinRegistries().detectors_2d.Create(GetParam(), params);
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
  // Three 80 x 60 artworks as the training views; each scene pastes one of them at its own place into
  // a 320 x 240 artwork of another seed.
  void SetUp() override {
    views_ = testing::ArtworkDatabase(3, 201, 80, 60);
    const Sample background = testing::ArtworkImageSample("background", 299, 320, 240);
    const int xs[] = {30, 150, 221};
    const int ys[] = {20, 90, 171};
    for (size_t i = 0; i < views_.size(); ++i) {
      PastedScene s;
      s.image.id = "scene_" + std::to_string(i);
      s.image.rgb = testing::PastedImage(background.rgb, views_[i].sample.rgb, xs[i], ys[i]);
      s.label = views_[i].label;
      s.box = {double(xs[i]), double(ys[i]), double(xs[i] + 80), double(ys[i] + 60)};
      scenes_.push_back(s);
    }
  }
  std::vector<LabeledSample> views_;
  std::vector<PastedScene> scenes_;
};

TEST_P(ObjectDetector2dConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(testing::BuiltinRegistries().detectors_2d, GetParam());
}

TEST_P(ObjectDetector2dConformanceTest, FindsAPastedObjectAtItsBox) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train(views_).ok());
  std::vector<evaluators::GroundTruthBox> truth;
  std::vector<evaluators::DetectionBox> detections;
  for (size_t i = 0; i < scenes_.size(); ++i) {
    const PastedScene& s = scenes_[i];
    const DetectionResult r = m->Detect(s.image);
    ASSERT_TRUE(r.status.ok()) << s.image.id << ": " << r.status.message();
    ASSERT_FALSE(r.detections.empty()) << s.image.id;
    EXPECT_EQ(r.detections.front().label, s.label) << s.image.id;
    EXPECT_GT(evaluators::IntersectionOverUnion(AsBox2d(r.detections.front().box), s.box), 0.9) << s.image.id;
    for (size_t k = 0; k < r.detections.size(); ++k) {
      const Detection2d& d = r.detections[k];
      EXPECT_TRUE(std::isfinite(d.score));
      EXPECT_TRUE(d.box.x_min >= 0 && d.box.y_min >= 0 && d.box.x_max <= 320 && d.box.y_max <= 240);
      EXPECT_TRUE(d.box.x_max > d.box.x_min && d.box.y_max > d.box.y_min);
      if (k > 0) EXPECT_GE(r.detections[k - 1].score, d.score);
      detections.push_back({int(i), d.label, AsBox2d(d.box), d.score});
    }
    truth.push_back({int(i), s.label, s.box, false});
    EXPECT_FALSE(r.times.stages.empty());
  }
  Result<evaluators::DetectionSummary> voc = evaluators::VocAveragePrecision(truth, detections, 0.5);
  ASSERT_TRUE(voc.ok()) << voc.status().message();
  EXPECT_DOUBLE_EQ(voc->mean_ap, 1.0);
}

TEST_P(ObjectDetector2dConformanceTest, BadTrainingAndUnusableImagesAreErrorsNotCrashes) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->Detect(scenes_[0].image).status.ok()) << "detect before Train";
  EXPECT_FALSE(m->Train({}).ok());
  std::vector<LabeledSample> no_image = views_;
  no_image[0].sample.rgb = RgbImage();
  const Status s = m->Train(no_image);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(no_image[0].sample.id), std::string::npos) << s.message();
  ASSERT_TRUE(m->Train(views_).ok());
  Sample empty;
  empty.id = "no_image";
  Sample tiny;
  tiny.id = "tiny";
  tiny.rgb = RgbImage(3, 3, 3, 0);
  for (const Sample& bad : {empty, tiny}) {
    const DetectionResult r = m->Detect(bad);
    EXPECT_FALSE(r.status.ok()) << bad.id;
    EXPECT_TRUE(r.detections.empty()) << bad.id;
  }
}

TEST_P(ObjectDetector2dConformanceTest, IsDeterministicAndSafeToCallConcurrently) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_TRUE(a->Train(views_).ok());
  ASSERT_TRUE(b->Train(views_).ok());
  std::vector<DetectionResult> sequential;
  for (const auto& s : scenes_) sequential.push_back(a->Detect(s.image));
  const std::vector<DetectionResult> parallel = testing::CallOnTwoThreads<DetectionResult>(
      scenes_.size(), [&](size_t i) { return a->Detect(scenes_[i].image); });
  for (size_t i = 0; i < scenes_.size(); ++i) {
    ExpectSameDetections(sequential[i], parallel[i], scenes_[i].image.id + " concurrent");
    ExpectSameDetections(sequential[i], b->Detect(scenes_[i].image), scenes_[i].image.id + " other instance");
  }
}

INSTANTIATE_TEST_SUITE_P(AllDetectors2d, ObjectDetector2dConformanceTest, ::testing::ValuesIn(Detector2dNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
