#include "methods/baselines/vfh_nn/vfh_nn_pose.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

namespace perceptbench {
namespace {

using nlohmann::json;

/// A camera-facing sphere cap (radius r, centre c) sampled on a 2 mm x/y grid, plus a small
/// plane patch to its right: an asymmetric cluster.
pcl::PointCloud<pcl::PointXYZRGB> Blob(const Eigen::Vector3f& c, float r = 0.04f) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (float x = -r; x <= r; x += 0.002f) {
    for (float y = -r; y <= r; y += 0.002f) {
      const float h = r * r - x * x - y * y;
      if (h <= 0) continue;
      pcl::PointXYZRGB p;
      p.getVector3fMap() = c + Eigen::Vector3f(x, y, -std::sqrt(h));
      cloud.push_back(p);
    }
  }
  for (float x = 0; x <= 0.04f; x += 0.002f) {
    for (float y = -0.02f; y <= 0.02f; y += 0.002f) {
      pcl::PointXYZRGB p;
      p.getVector3fMap() = c + Eigen::Vector3f(r + 0.005f + x, y, 0.0f);
      cloud.push_back(p);
    }
  }
  return cloud;
}

Sample MakePoseSample(const std::string& id, pcl::PointCloud<pcl::PointXYZRGB> cloud) {
  Sample s;
  s.id = id;
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(std::move(cloud));
  return s;
}

CadModel Model(const std::string& id) {
  CadModel m;
  m.id = id;
  m.category = id;
  return m;
}

TEST(VfhNnPoseTest, NestedParamsAreValidatedWithTheirKeyPath) {
  EXPECT_EQ(VfhNnPoseEstimator::Create(json{{"vfh", {{"min_points", 1}}}}).status().message(),
            "vfh.min_points: must be >= 3 (got 1)");
  EXPECT_EQ(VfhNnPoseEstimator::Create(json{{"vfh", {{"metrik", "l1"}}}}).status().message().rfind(
                "vfh.metrik: unknown key", 0),
            0u);
  EXPECT_EQ(VfhNnPoseEstimator::Create(json{{"max_hypotheses", 0}}).status().message(),
            "max_hypotheses: must be in [1, 1000] (got 0)");
  Result<std::unique_ptr<PoseEstimator>> ok = VfhNnPoseEstimator::Create(json{{"vfh", {{"metric", "l1"}}}});
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_EQ(ok.value()->ParamsJson()["vfh"]["metric"], "l1");
  EXPECT_EQ(ok.value()->ParamsJson()["vfh"]["voxel_leaf_m"], 0.005);  // nested defaults kept
}

TEST(VfhNnPoseTest, RecoversTheTrainingPoseAndFollowsATranslation) {
  // Training view: the blob at 0.8 m, object frame rotated 30 degrees about the optical axis and
  // offset, so the pose is not trivial.
  Pose T_cam_obj = Pose::Identity();
  T_cam_obj.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_cam_obj.translation() = Eigen::Vector3d(0.01, -0.02, 0.8);
  PoseTrainingSet training;
  training.models = {Model("blob"), Model("ball")};
  training.views.push_back({"blob", MakePoseSample("blob/view_0", Blob({0, 0, 0.8f})), T_cam_obj});
  pcl::PointCloud<pcl::PointXYZRGB> ball;
  for (const auto& p : Blob({0, 0, 0.8f}, 0.06f)) {
    if (p.z < 0.8f - 1e-4f) ball.push_back(p);  // only the cap: a different shape
  }
  training.views.push_back({"ball", MakePoseSample("ball/view_0", ball), Pose::Identity()});

  Result<std::unique_ptr<PoseEstimator>> made = VfhNnPoseEstimator::Create(json{{"max_hypotheses", 1}});
  ASSERT_TRUE(made.ok());
  PoseEstimator& m = *made.value();
  ASSERT_TRUE(m.Train(training).ok());

  // The same view again: the training pose exactly (up to float rounding of the centroid).
  RecognitionResult same = m.Recognize(MakePoseSample("query_same", Blob({0, 0, 0.8f})));
  ASSERT_TRUE(same.status.ok()) << same.status.message();
  ASSERT_EQ(same.hypotheses.size(), 1u);  // max_hypotheses
  EXPECT_EQ(same.hypotheses[0].model_id, "blob");
  EXPECT_EQ(same.hypotheses[0].segment, -1);
  EXPECT_EQ(same.hypotheses[0].attributes.at("nearest_view"), "blob/view_0");
  EXPECT_EQ(same.hypotheses[0].attributes.at("distance"), "0");
  EXPECT_TRUE(same.hypotheses[0].T_cam_obj.isApprox(T_cam_obj, 1e-6)) << same.hypotheses[0].T_cam_obj.matrix();
  for (const char* stage : {"sanitize", "normals", "descriptor", "search", "pose"}) {
    EXPECT_TRUE(same.times.Has(stage)) << stage;
  }

  // Shifted sideways by 5 cm: VFH barely changes (viewpoint component only), the translation
  // follows the centroid.
  RecognitionResult shifted = m.Recognize(MakePoseSample("query_shifted", Blob({0.05f, 0, 0.8f})));
  ASSERT_TRUE(shifted.status.ok()) << shifted.status.message();
  EXPECT_EQ(shifted.hypotheses[0].model_id, "blob");
  EXPECT_NEAR((shifted.hypotheses[0].T_cam_obj.translation() - T_cam_obj.translation()).x(), 0.05, 1e-5);
  EXPECT_NEAR((shifted.hypotheses[0].T_cam_obj.translation() - T_cam_obj.translation()).y(), 0.0, 1e-5);
}

TEST(VfhNnPoseTest, TrainingErrorsNameTheViewOrModel) {
  Result<std::unique_ptr<PoseEstimator>> made = VfhNnPoseEstimator::Create(json::object());
  ASSERT_TRUE(made.ok());
  PoseTrainingSet only_models;
  only_models.models = {Model("blob")};
  EXPECT_EQ(made.value()->Train(only_models).message(),
            "pcl_vfh_nn_pose: no training views (this method learns from views)");
  PoseTrainingSet bad_pose;
  bad_pose.models = {Model("blob")};
  Pose nan_pose = Pose::Identity();
  nan_pose.translation().x() = std::nan("");
  bad_pose.views.push_back({"blob", MakePoseSample("v0", Blob({0, 0, 0.8f})), nan_pose});
  EXPECT_EQ(made.value()->Train(bad_pose).message(),
            "pcl_vfh_nn_pose: training view 0 of 1 (\"v0\", model \"blob\"): non-finite T_cam_obj");
}

}  // namespace
}  // namespace perceptbench
