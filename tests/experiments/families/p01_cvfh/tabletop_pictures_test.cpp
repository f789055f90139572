// The trial pictures of the p01 recognition family: an estimate the family's rule judges correct (the
// right model at the true pose, MSSD 0) is outlined green, one it judges wrong (10 cm off, MSSD far over
// 0.1 x diameter) red, an object without an estimate yellow; read back from the written PNG. The
// recognition gallery puts the scene with the most wrong objects first.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "datasets/core/camera.h"
#include "experiments/families/kit/overlay_picture.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "experiments/runner/worker_context.h"
#include "tests/support/test_support.h"

namespace perceptbench::experiments::p01 {
namespace {

namespace fs = std::filesystem;

/// Pixels of `image` (BGR as OpenCV reads it) in the box [u0, u1) x [v0, v1) with exactly `c`.
int CountColour(const cv::Mat& image, kit::Rgb c, int u0, int u1, int v0, int v1) {
  int n = 0;
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) {
      const cv::Vec3b p = image.at<cv::Vec3b>(v, u);
      n += p[2] == c.r && p[1] == c.g && p[0] == c.b;
    }
  }
  return n;
}

TEST(TabletopPicturesTest, CorrectEstimateIsOutlinedGreenWrongOneRedMissedYellow) {
  TabletopParams p;
  p.categories = {"mug"};
  auto models = PrepareModels(p, /*seed=*/1);
  ASSERT_TRUE(models.ok()) << models.status().message();
  const PreparedModel& mug = models->front();
  // Three mugs 0.8 m ahead: left (its estimate is the truth), middle (estimated 10 cm to the right of
  // its truth, drawn on the right half), and one without an estimate whose sensor mask is in the
  // lower right corner.
  Pose T_left = Pose::Identity(), T_mid = Pose::Identity();
  T_left.translation() = Eigen::Vector3d(-0.12, 0.0, 0.8);
  T_mid.translation() = Eigen::Vector3d(0.0, 0.0, 0.8);
  Pose T_mid_est = T_mid;
  T_mid_est.translation().x() += 0.10;
  const bool left_correct = MssdOverDiameter(mug, T_left, T_left) <= p.correct_mssd_fraction;
  const bool mid_correct = MssdOverDiameter(mug, T_mid_est, T_mid) <= p.correct_mssd_fraction;
  ASSERT_TRUE(left_correct);
  ASSERT_FALSE(mid_correct);

  SceneDraw draw;
  draw.view.intrinsics = CameraIntrinsics::KinectV1(320, 240);
  draw.view.depth = DepthImage(320, 240, 1, 1.5f);  // a flat wall: the picture is the shaded depth
  draw.view.mask = MaskImage(320, 240, 1, 0);
  for (int v = 200; v < 230; ++v) {
    for (int u = 280; u < 310; ++u) draw.view.mask.at(u, v) = 3;
  }
  for (int id = 1; id <= 3; ++id) draw.scene.objects.push_back(ObjectInstance{});
  draw.scene.objects[2].instance_id = 3;
  std::vector<DrawnEstimate> drawn = {{0, true, mug.model.id, T_left, left_correct},
                                      {1, true, mug.model.id, T_mid_est, mid_correct},
                                      {2, false, "", Pose::Identity(), false}};

  const fs::path dir = test_support::FreshTempDir("p01_pictures");
  WorkerContext context(0);
  context.BeginTrial("scene=01", (dir / "staging").string());
  const TrialInputs in{&p, &*models, nullptr, 1};
  auto path = WriteRecognitionPicture("vfh_a", drawn, draw, in, context);
  context.EndTrial();
  ASSERT_TRUE(path.ok()) << path.status().message();
  EXPECT_EQ(fs::path(*path).filename(), "vfh_a.png");
  const cv::Mat image = cv::imread((dir / "staging" / "vfh_a.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 320);
  ASSERT_EQ(image.rows, 240);
  // The left mug projects left of the centre (u < 160), the misplaced estimate right of it.
  EXPECT_GT(CountColour(image, kit::kCorrectColour, 0, 160, 0, 240), 50);
  EXPECT_EQ(CountColour(image, kit::kWrongColour, 0, 160, 0, 240), 0);
  EXPECT_GT(CountColour(image, kit::kWrongColour, 160, 320, 0, 200), 50);
  EXPECT_EQ(CountColour(image, kit::kCorrectColour, 160, 320, 0, 240), 0);
  // The missed object: its mask's outline (2 px inside its 30 x 30 square), not its interior.
  EXPECT_EQ(CountColour(image, kit::kMissedColour, 280, 310, 200, 230), 30 * 30 - 26 * 26);
  const cv::Mat thumb = cv::imread((dir / "staging" / "vfh_a.thumb.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(thumb.cols, kit::kThumbnailWidth);
  EXPECT_EQ(thumb.rows, 150);
  fs::remove_all(dir);
}

reports::ResultRow PictureRow(const std::string& scene, const std::string& method, double correct) {
  reports::ResultRow r;
  r.trial_id = scene + "/object";
  r.method = method;
  r.labels["scene"] = scene;
  r.labels["picture"] = "artifacts/" + scene + "/" + method + ".png";
  r.values["correct"] = correct;
  r.values["visual_correct"] = correct;
  return r;
}

TEST(TabletopPicturesTest, GalleryHasOneItemPerSceneAndMethodWithItsWrongObjectsAsBadness) {
  const std::vector<reports::ResultRow> rows = {PictureRow("s1", "a", 1), PictureRow("s1", "a", 1),
                                                PictureRow("s2", "a", 0), PictureRow("s2", "a", 1),
                                                PictureRow("s2", "b", 0), PictureRow("s2", "b", 0)};
  reports::ExperimentReport report;
  AddRecognitionGallery(rows, &report);
  ASSERT_EQ(report.galleries.size(), 1u);
  const auto& items = report.galleries[0].items;
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].title, "s1, a");
  EXPECT_EQ(items[0].badness, 0);
  EXPECT_EQ(items[1].badness, 1);
  EXPECT_EQ(items[2].badness, 2);
  EXPECT_EQ(items[2].caption, "0 of 2 objects correct, 0 visually correct");
  EXPECT_EQ(items[2].thumbnail, "artifacts/s2/b.thumb.png");
}

}  // namespace
}  // namespace perceptbench::experiments::p01
