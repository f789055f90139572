// Texture filtering (mipmaps, anisotropy) and light colour of the OSMesa renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "renderers/osmesa/osmesa_renderer.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

// A floor (z = 0, x in [-4, 4], y in [0, 4] metres) textured with a black and white checkerboard of
// 2 x 16-texel cells on 2048 x 2048 texels: cells 7.8 mm across (x) and 31 mm along (y).
Mesh CheckerFloor() {
  Mesh m;
  m.vertices = {{-4, 0, 0}, {4, 0, 0}, {4, 4, 0}, {-4, 4, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  auto texture = std::make_shared<RgbImage>(2048, 2048, 3);
  for (int v = 0; v < 2048; ++v) {
    for (int u = 0; u < 2048; ++u) {
      for (int c = 0; c < 3; ++c) texture->at(u, v, c) = ((u / 2 + v / 16) % 2) ? 255 : 0;
    }
  }
  m.texture = texture;
  return m;
}

struct Region {
  int u0, v0, u1, v1;  // pixels, [u0, u1) x [v0, v1)
};

// Energy of the grey image in `r` above a normalised radial frequency of 0.05 cycles/px (DFT, DC and
// the lowest frequencies excluded), per pixel: the power of the pattern a correctly filtered
// render of an unresolvable checkerboard (uniform grey) does not have.
double HighFrequencyEnergy(const RgbImage& rgb, const Region& r) {
  cv::Mat grey(r.v1 - r.v0, r.u1 - r.u0, CV_32F);
  for (int v = r.v0; v < r.v1; ++v) {
    for (int u = r.u0; u < r.u1; ++u) grey.at<float>(v - r.v0, u - r.u0) = rgb.at(u, v, 1);
  }
  grey -= cv::mean(grey)[0];
  cv::Mat spectrum;
  cv::dft(grey, spectrum, cv::DFT_COMPLEX_OUTPUT);
  double energy = 0;
  for (int y = 0; y < spectrum.rows; ++y) {
    for (int x = 0; x < spectrum.cols; ++x) {
      const double fy = std::min(y, spectrum.rows - y) / double(spectrum.rows);
      const double fx = std::min(x, spectrum.cols - x) / double(spectrum.cols);
      if (std::hypot(fx, fy) < 0.05) continue;
      const cv::Vec2f c = spectrum.at<cv::Vec2f>(y, x);
      energy += double(c[0]) * c[0] + double(c[1]) * c[1];
    }
  }
  return energy / (double(grey.total()) * grey.total());  // Parseval: mean squared amplitude
}

class TextureSamplingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    renderer_ = testing::MakeRenderer();
    ASSERT_NE(renderer_, nullptr);
    floor_ = renderer_->Upload(CheckerFloor()).value();
    // 0.3 m above the floor, looking along +y and 12 degrees down: the floor recedes to a grazing angle.
    const Eigen::Vector3d eye(0, 0, 0.3);
    T_world_cam_ = LookAt(eye, eye + Eigen::Vector3d(0, std::cos(0.21), -std::sin(0.21)), {0, 0, 1});
  }
  RenderedView Render(const RenderOptions& options) {
    return renderer_->Render(k_, T_world_cam_, {{floor_, Pose::Identity(), 1}}, options).value();
  }
  // The image rows whose floor depth lies in [z0, z1] metres (the floor covers every column there).
  Region Rows(const RenderedView& view, double z0, double z1) const {
    Region r{40, -1, k_.width - 40, -1};
    for (int v = 0; v < k_.height; ++v) {
      const float z = view.depth.at(k_.width / 2, v);
      if (z >= z0 && z <= z1) {
        if (r.v0 < 0) r.v0 = v;
        r.v1 = v + 1;
      }
    }
    return r;
  }
  std::unique_ptr<Renderer> renderer_;
  CameraIntrinsics k_;
  MeshHandle floor_ = -1;
  Pose T_world_cam_;
};

TEST_F(TextureSamplingTest, MipmapsRemoveMoireAtGrazingAngles) {
  RenderOptions bilinear;
  bilinear.texture_filter = TextureFilter::kBilinear;
  const RenderedView aliased = Render(bilinear);
  const RenderedView mipmapped = Render({});  // trilinear is the default
  const Region far = Rows(mipmapped, 2.0, 3.5);
  ASSERT_GT(far.v1 - far.v0, 20);
  const double e_aliased = HighFrequencyEnergy(aliased.rgb, far);
  const double e_mipmapped = HighFrequencyEnergy(mipmapped.rgb, far);
  RecordProperty("far_energy_bilinear", std::to_string(e_aliased));
  RecordProperty("far_energy_trilinear", std::to_string(e_mipmapped));
  // Without mipmaps the far checkerboard aliases into a pattern of tens of grey levels (a 0/255
  // checkerboard at random phase has 127.5^2 ~ 16000); mipmapped, it is a uniform grey.
  EXPECT_GT(e_aliased, 1000);
  EXPECT_LT(e_mipmapped, 4.0) << "a standard deviation of 2 grey levels";
  EXPECT_LT(e_mipmapped, 0.01 * e_aliased);
}

TEST_F(TextureSamplingTest, AnisotropicFilteringKeepsDetailWithoutMoire) {
  const float max_aniso = renderer_->MaxTextureAnisotropy();
  RecordProperty("max_anisotropy", std::to_string(max_aniso));
  if (max_aniso <= 1.0f) GTEST_SKIP() << "the GL has no GL_EXT_texture_filter_anisotropic";
  RenderOptions aniso;
  aniso.max_anisotropy = 16;
  const RenderedView sharp = Render(aniso), blurred = Render({});
  RenderOptions bilinear;
  bilinear.texture_filter = TextureFilter::kBilinear;
  const Region far = Rows(sharp, 2.0, 3.5), mid = Rows(sharp, 0.8, 1.2);
  EXPECT_LT(HighFrequencyEnergy(sharp.rgb, far), 0.5 * HighFrequencyEnergy(Render(bilinear).rgb, far));
  // At ~1 m a pixel spans ~0.5 texel across and ~3.4 texels along the view: trilinear takes the
  // mipmap level of the long axis and blurs the 2-texel-wide cells towards grey, anisotropic
  // filtering samples along the long axis at the short axis' level and keeps their contrast.
  const double e_sharp = HighFrequencyEnergy(sharp.rgb, mid), e_blurred = HighFrequencyEnergy(blurred.rgb, mid);
  RecordProperty("mid_energy_anisotropic", std::to_string(e_sharp));
  RecordProperty("mid_energy_trilinear", std::to_string(e_blurred));
  EXPECT_GT(e_sharp, 2 * e_blurred);
}

TEST_F(TextureSamplingTest, LightColourScalesEachChannel) {
  RenderOptions tinted;
  tinted.light_rgb = Eigen::Vector3f(0.5f, 1.0f, 2.0f);
  RenderOptions nearest;  // large flat squares on screen: compare like pixels
  nearest.texture_filter = TextureFilter::kNearest;
  tinted.texture_filter = TextureFilter::kNearest;
  const RenderedView white = Render(nearest), coloured = Render(tinted);
  int compared = 0;
  for (int v = k_.height - 60; v < k_.height; ++v) {
    for (int u = 0; u < k_.width; ++u) {
      const int r = white.rgb.at(u, v, 0), g = white.rgb.at(u, v, 1), b = white.rgb.at(u, v, 2);
      EXPECT_NEAR(coloured.rgb.at(u, v, 0), 0.5 * r, 1.0);
      EXPECT_EQ(coloured.rgb.at(u, v, 1), g);
      EXPECT_NEAR(coloured.rgb.at(u, v, 2), std::min(255.0, 2.0 * b), 1.0);
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
  RenderOptions bad;
  bad.light_rgb.x() = -1;
  EXPECT_FALSE(renderer_->Render(k_, T_world_cam_, {{floor_, Pose::Identity(), 1}}, bad).ok());
}

TEST(LightingParamsTest, DefaultsGiveTheDefaultRenderOptions) {
  RenderOptions options;
  options.ambient = 0.9f;
  LightingParams().ApplyTo(&options);
  const RenderOptions defaults;
  EXPECT_EQ(options.light_dir_cam, defaults.light_dir_cam);
  EXPECT_EQ(options.light_rgb, defaults.light_rgb);
  EXPECT_EQ(options.ambient, defaults.ambient);
  LightingParams p;
  p.colour = {1.0, 0.5, 0.25};
  p.intensity = 2;
  p.direction_cam = {0, 0, 2};
  p.ApplyTo(&options);
  EXPECT_EQ(options.light_rgb, Eigen::Vector3f(2.0f, 1.0f, 0.5f));
  EXPECT_EQ(options.light_dir_cam, Eigen::Vector3f(0, 0, 1));
  p.colour = {1, -1, 1};
  EXPECT_NE(p.Validate().message().find("colour[1]"), std::string::npos) << p.Validate().message();
  p = {};
  p.direction_cam = {0, 0};
  EXPECT_NE(p.Validate().message().find("direction_cam"), std::string::npos);
  p = {};
  p.ambient = 1.5;
  EXPECT_NE(p.Validate().message().find("ambient"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench
