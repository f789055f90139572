// opencv_linemod beyond the conformance suite: templates at scale steps find a scaled object, positions are
// refined to the pixel, a view's depth mask makes the box the object's (not the view's), views without gradient are counted and a label without
// any template is an error, and the depth-normal modality needs depth.
#include "methods/baselines/opencv_images/linemod_detector.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "experiments/evaluators/detection_metrics.h"
#include "tests/methods/conformance/image_conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

double Iou(const ImageBox& b, const evaluators::Box2d& truth) {
  return evaluators::IntersectionOverUnion({b.x_min, b.y_min, b.x_max, b.y_max}, truth);
}

std::unique_ptr<ObjectDetector2d> MakeLinemod(const json& params) {
  auto m = LinemodDetector::Create(params);
  EXPECT_TRUE(m.ok()) << m.status().message();
  return m.ok() ? std::move(m).value() : nullptr;
}

TEST(LinemodDetectorTest, ScaleStepsFindAScaledObject) {
  const LabeledSample view = testing::ArtworkDatabase(1, 401, 96, 72).front();
  // The object at 0.8 of its template size: 77 x 58 pixels at (120, 70).
  const Sample background = testing::ArtworkImageSample("background", 499, 320, 240);
  Sample scene;
  scene.id = "scene";
  scene.rgb = testing::PastedImage(background.rgb, testing::ResizedImage(view.sample.rgb, 77, 58), 120, 70);
  const evaluators::Box2d truth{120, 70, 197, 128};
  auto multi = MakeLinemod(json{{"scale_min", 0.7}, {"scale_max", 1.1}, {"scale_steps", 9}});
  ASSERT_NE(multi, nullptr);
  const Status trained = multi->Train({view});
  ASSERT_TRUE(trained.ok()) << trained.message();
  EXPECT_EQ(static_cast<LinemodDetector*>(multi.get())->templates(), 9);
  const DetectionResult found = multi->Detect(scene);
  ASSERT_TRUE(found.status.ok()) << found.status.message();
  ASSERT_FALSE(found.detections.empty());
  EXPECT_EQ(found.detections.front().label, view.label);
  EXPECT_GT(Iou(found.detections.front().box, truth), 0.8);
  EXPECT_GT(found.detections.front().score, 0.8);  // min_similarity 80 %
  EXPECT_LE(found.detections.front().score, 1.0);
}

TEST(LinemodDetectorTest, PositionsAreRefinedToThePixelWithinTheSpreading) {
  // The spread response maps (T = 5) are flat within +-2 px; the refined box sits on the pasted object's pixel
  // at every offset modulo T.
  const LabeledSample view = testing::ArtworkDatabase(1, 201, 80, 60).front();
  const Sample background = testing::ArtworkImageSample("background", 299, 320, 240);
  auto m = MakeLinemod(json::object());
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train({view}).ok());
  for (int k = 0; k < 5; ++k) {
    const int x = 60 + 11 * k, y = 40 + 7 * k;
    Sample scene;
    scene.id = "scene_" + std::to_string(k);
    scene.rgb = testing::PastedImage(background.rgb, view.sample.rgb, x, y);
    const DetectionResult found = m->Detect(scene);
    ASSERT_TRUE(found.status.ok()) << found.status.message();
    ASSERT_FALSE(found.detections.empty()) << scene.id;
    EXPECT_DOUBLE_EQ(found.detections.front().box.x_min, x) << scene.id;
    EXPECT_DOUBLE_EQ(found.detections.front().box.y_min, y) << scene.id;
  }
}

TEST(LinemodDetectorTest, TheViewsDepthMaskMakesTheBoxTheObjects) {
  LabeledSample view = testing::ArtworkDatabase(1, 403, 96, 72).front();
  // Depth only on a 60 x 40 object at (18, 16) of the view; the rest is background without a return.
  view.sample.depth = DepthImage(96, 72, 1, 0.0f);
  for (int v = 16; v < 56; ++v) {
    for (int u = 18; u < 78; ++u) view.sample.depth.at(u, v) = 0.8f;
  }
  const Sample background = testing::ArtworkImageSample("background", 599, 320, 240);
  Sample scene;
  scene.id = "scene";
  scene.rgb = testing::PastedImage(background.rgb, view.sample.rgb, 100, 60);
  auto m = MakeLinemod(json::object());
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train({view}).ok());
  const DetectionResult found = m->Detect(scene);
  ASSERT_TRUE(found.status.ok()) << found.status.message();
  ASSERT_FALSE(found.detections.empty());
  const ImageBox& b = found.detections.front().box;
  EXPECT_DOUBLE_EQ(b.width(), 60.0);
  EXPECT_DOUBLE_EQ(b.height(), 40.0);
  EXPECT_GT(Iou(b, {118, 76, 178, 116}), 0.9);
}

TEST(LinemodDetectorTest, ViewsWithoutGradientAreCountedAndALabelWithoutTemplatesIsAnError) {
  std::vector<LabeledSample> views = testing::ArtworkDatabase(2, 405, 96, 72);
  LabeledSample flat = views[0];
  flat.sample.id = "flat_view";
  flat.sample.rgb = RgbImage(96, 72, 3, 128);  // one grey: no gradient, no template
  views.push_back(flat);
  auto m = MakeLinemod(json::object());
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train(views).ok());
  EXPECT_EQ(static_cast<LinemodDetector*>(m.get())->templates(), 2);
  EXPECT_EQ(static_cast<LinemodDetector*>(m.get())->views_without_template(), 1);
  LabeledSample alone = flat;
  alone.label = "flat_object";
  views.push_back(alone);
  const Status s = m->Train(views);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("flat_object"), std::string::npos) << s.message();
  EXPECT_EQ(static_cast<LinemodDetector*>(m.get())->templates(), 2) << "the previous training is kept";
}

TEST(LinemodDetectorTest, DepthNormalsNeedDepth) {
  const std::vector<LabeledSample> views = testing::ArtworkDatabase(1, 407, 96, 72);
  auto m = MakeLinemod(json{{"modalities", "color_gradient_depth_normal"}});
  ASSERT_NE(m, nullptr);
  const Status s = m->Train(views);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("no depth"), std::string::npos) << s.message();
  auto bad = LinemodDetector::Create(json{{"min_similarity", 120}});
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("min_similarity"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench
