// The Kinect model's registered mode (kinect_model.h, registered_to_rgb): a box 1.0 m in front of a wall
// at 1.5 m, seen by a 640 x 480 camera (fx = 525 px), noise stages off. A camera offset by b along x
// hides a strip of the wall beside the box of width fx b (1 / 1.0 - 1 / 1.5) px on the side away from it:
//  - ideal registration (default): the projector at +0.075 m shadows 13.1 px left of the box, nothing right;
//  - registered_to_rgb: the projector at -0.025 + 0.075 = +0.05 m shadows 8.75 px left, and the IR camera at
//    -0.025 m does not see 4.4 px right of the box.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <utility>

#include "renderers/sensors/kinect_model.h"

namespace perceptbench {
namespace {

constexpr int kBoxLeft = 300, kBoxRight = 340;  // box columns [left, right)

RenderedView BoxBeforeWall() {
  RenderedView view;
  view.intrinsics = CameraIntrinsics::KinectV1(640, 480);
  view.depth = DepthImage(640, 480, 1, 1.5f);
  view.normals = NormalImage(640, 480, 3, 0.0f);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      view.normals.at(u, v, 2) = -1.0f;  // facing the camera: incidence 0
      if (u >= kBoxLeft && u < kBoxRight && v >= 200 && v < 280) view.depth.at(u, v) = 1.0f;
    }
  }
  return view;
}

KinectNoiseParams GeometryOnly() {
  KinectNoiseParams p;
  p.lateral_noise = false;
  p.axial_noise = false;
  p.quantize_disparity = false;
  return p;
}

// Pixels without depth in row 240 next to the box: {left of it, right of it}.
std::pair<int, int> HolesBesideTheBox(const RenderedView& noisy) {
  int left = 0, right = 0;
  for (int u = 0; u < 640; ++u) {
    if (noisy.depth.at(u, 240) > 0.0f) continue;
    (u < kBoxLeft ? left : right) += 1;
    EXPECT_TRUE(u < kBoxLeft || u >= kBoxRight) << "the box itself keeps its depth at u = " << u;
  }
  return {left, right};
}

TEST(KinectRegistrationTest, RegisteredModeHidesWhatTheIrCameraCannotSee) {
  const RenderedView clean = BoxBeforeWall();
  KinectNoiseParams p = GeometryOnly();
  const auto ideal = HolesBesideTheBox(ApplyKinectNoise(clean, p, 1).value());
  EXPECT_NEAR(ideal.first, 525 * 0.075 / 3, 1.5);  // 13.1 px of projector shadow
  EXPECT_EQ(ideal.second, 0);
  p.registered_to_rgb = true;
  const auto registered = HolesBesideTheBox(ApplyKinectNoise(clean, p, 1).value());
  EXPECT_NEAR(registered.first, 525 * 0.05 / 3, 1.5);   // 8.75 px
  EXPECT_NEAR(registered.second, 525 * 0.025 / 3, 1.5);  // 4.4 px
  // Without the projector's shadow only the IR camera's occlusion is left.
  p.projector_shadow = false;
  const auto ir_only = HolesBesideTheBox(ApplyKinectNoise(clean, p, 1).value());
  EXPECT_EQ(ir_only.first, 0);
  EXPECT_EQ(ir_only.second, registered.second);
}

TEST(KinectRegistrationTest, RegisteredModeKeepsRgbAndMaskAligned) {
  RenderedView clean = BoxBeforeWall();
  clean.rgb = RgbImage(640, 480, 3, 7);
  clean.mask = MaskImage(640, 480, 1, 1);
  KinectNoiseParams p = GeometryOnly();
  p.registered_to_rgb = true;
  const RenderedView noisy = ApplyKinectNoise(clean, p, 1).value();
  EXPECT_EQ(noisy.rgb.data, clean.rgb.data);  // the RGB camera's image, untouched
  ASSERT_EQ(noisy.mask.width, 640);
  for (int u = 0; u < 640; ++u) EXPECT_EQ(noisy.mask.at(u, 240) != 0, noisy.depth.at(u, 240) > 0.0f) << u;
  p.rgb_to_ir_offset_x_m = std::numeric_limits<double>::infinity();
  EXPECT_NE(ApplyKinectNoise(clean, p, 1).status().message().find("rgb_to_ir_offset_x_m"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench
