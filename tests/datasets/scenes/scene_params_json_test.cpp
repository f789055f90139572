#include "datasets/scenes/scene_params_json.h"

#include <gtest/gtest.h>

namespace perceptbench {
namespace {

TEST(SceneParamsJsonTest, TabletopRoundTrip) {
  TabletopSceneParams p;
  p.num_objects = 7;
  p.num_occluders = 2;
  p.upright = true;
  p.resting.min_stability_margin_m = 0.003;
  p.visibility_intrinsics = CameraIntrinsics::KinectV1(160, 120);
  p.target_visib_fract_max = 0.5;
  const std::string text = TabletopSceneParamsToJson(p);
  const auto back = TabletopSceneParamsFromJson(text);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(TabletopSceneParamsToJson(*back), text);
  EXPECT_EQ(back->visibility_intrinsics.width, 160);
  EXPECT_EQ(back->resting.min_stability_margin_m, 0.003);
  EXPECT_EQ(back->num_occluders, 2);
}

TEST(SceneParamsJsonTest, ErrorsNameTheKey) {
  auto r = TabletopSceneParamsFromJson(R"({"resting": {"angle": 2}})", "scene");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("scene.resting.angle: unknown key; valid keys: coplanar_angle_deg, min_stability_margin_m"), std::string::npos)
      << r.status().message();
  r = TabletopSceneParamsFromJson(R"({"num_objects": 2.5})");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("tabletop.num_objects"), std::string::npos) << r.status().message();
  r = TabletopSceneParamsFromJson(R"({"camera_tilt_max_deg": 120})");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("camera_tilt"), std::string::npos) << r.status().message();
  EXPECT_FALSE(TabletopSceneParamsFromJson(R"({"visibility_intrinsics": {"width": -3}})").ok());
}

TEST(SceneParamsJsonTest, StreetRoundTrip) {
  StreetSceneParams p;
  p.num_objects = 20;
  p.max_distance_m = 30;
  const std::string text = StreetSceneParamsToJson(p);
  const auto back = StreetSceneParamsFromJson(text);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(StreetSceneParamsToJson(*back), text);
  EXPECT_FALSE(StreetSceneParamsFromJson(R"({"max_distance_m": 1000})").ok());
  EXPECT_FALSE(StreetSceneParamsFromJson(R"({"sensor": 1})").ok());
}

}  // namespace
}  // namespace perceptbench
