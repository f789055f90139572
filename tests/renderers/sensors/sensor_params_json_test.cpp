#include "renderers/sensors/sensor_params_json.h"

#include <gtest/gtest.h>

namespace perceptbench {
namespace {

TEST(SensorParamsJsonTest, KinectRoundTrip) {
  KinectNoiseParams p;
  p.mode = KinectNoiseParams::Mode::kIsotropicGaussian;
  p.gaussian_sigma_mm = 2.5;
  p.projector_shadow = false;
  p.projector_offset_x_m = -0.075;
  p.max_range_m = 3.5;
  const std::string text = KinectNoiseParamsToJson(p);
  const auto back = KinectNoiseParamsFromJson(text);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(KinectNoiseParamsToJson(*back), text);
  EXPECT_EQ(back->mode, KinectNoiseParams::Mode::kIsotropicGaussian);
  EXPECT_EQ(back->gaussian_sigma_mm, 2.5);
  EXPECT_FALSE(back->projector_shadow);
  // Absent keys keep defaults; the canonical text differs when any field differs.
  const auto partial = KinectNoiseParamsFromJson(R"({"axial_noise": false})");
  ASSERT_TRUE(partial.ok());
  EXPECT_FALSE(partial->axial_noise);
  EXPECT_EQ(partial->baseline_m, 0.075);
  EXPECT_NE(KinectNoiseParamsToJson(*partial), KinectNoiseParamsToJson(KinectNoiseParams()));
}

TEST(SensorParamsJsonTest, KinectErrorsNameTheKey) {
  auto r = KinectNoiseParamsFromJson(R"({"baseline": 0.07})", "sensors.kinect");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message().rfind("sensors.kinect.baseline: unknown key; valid keys: axial_noise, baseline_m,", 0), 0u)
      << r.status().message();
  r = KinectNoiseParamsFromJson(R"({"baseline_m": "wide"})");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("kinect.baseline_m"), std::string::npos) << r.status().message();
  r = KinectNoiseParamsFromJson(R"({"mode": "perlin"})");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("nguyen2012"), std::string::npos) << r.status().message();
  r = KinectNoiseParamsFromJson(R"({"min_range_m": 5.0})");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("max_range_m"), std::string::npos) << r.status().message();
  EXPECT_FALSE(KinectNoiseParamsFromJson("[1, 2]").ok());
  EXPECT_FALSE(KinectNoiseParamsFromJson("{not json").ok());
}

TEST(SensorParamsJsonTest, LidarRoundTrip) {
  LidarParams p;
  p.layout = LidarParams::BeamLayout::kCustom;
  p.custom_elevations_deg = {-15, -1, 1, 15};
  p.azimuth_step_deg = 0.2;
  p.range_noise_sigma_m = 0.03;
  const std::string text = LidarParamsToJson(p);
  const auto back = LidarParamsFromJson(text);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(LidarParamsToJson(*back), text);
  EXPECT_EQ(back->custom_elevations_deg, p.custom_elevations_deg);
  const auto bad = LidarParamsFromJson(R"({"layout": "custom"})");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("custom_elevations_deg"), std::string::npos) << bad.status().message();
  EXPECT_TRUE(LidarParamsFromJson(R"({"layout": "hdl64e_utexas_calibration", "azimuth_step_deg": 0.09})").ok());
}

}  // namespace
}  // namespace perceptbench
