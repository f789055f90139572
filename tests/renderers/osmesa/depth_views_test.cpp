// Many small depth-only views (renderers/depth_views.h): every method gives each view the depth that
// a single Render of that view gives (one per draw bit for bit; the atlas tiles and the instanced
// tiles with the same pixels covered and the depth within a stated tolerance), the same bits on any
// thread, and bad requests are errors.
#include "renderers/depth_views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "datasets/worlds/building.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/routes.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

// The planes-only floor p10 localizes in (worlds defaults, one floor, seed 3) and particle-like
// cameras: 300 poses along the room tour, each turned by a yaw of up to +-0.3 rad about the vertical.
struct DepthViewsScene {
  Mesh mesh;
  std::vector<Pose> views;
};

const DepthViewsScene& DepthViewsFloor() {
  static const DepthViewsScene scene = [] {
    worlds::BuildingParams params;
    params.num_floors = 1;
    const worlds::Building b = worlds::GenerateBuilding(params, 3).value();
    DepthViewsScene s;
    s.mesh = worlds::StructureMesh(b, /*planes_only=*/true);
    const Trajectory route =
        worlds::MakeRouteTrajectory(b, 0, worlds::RoomTour(b, 0), worlds::RouteParams{}, 1).value();
    for (int i = 0; i < 300; ++i) {
      Pose T = route[size_t(i) * route.size() / 300].pose();
      const double yaw = 0.3 * std::sin(0.7 * i);
      T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
      s.views.push_back(T);
    }
    return s;
  }();
  return scene;
}

RenderOptions DepthOnly() {
  RenderOptions o;
  o.rgb = false;
  o.mask = false;
  return o;
}

// Depth of each view by one Render each.
std::vector<float> SingleRenders(const DepthViewsScene& scene, const CameraIntrinsics& k) {
  auto renderer = testing::MakeRenderer();
  const MeshHandle h = renderer->Upload(scene.mesh).value();
  std::vector<float> out;
  for (const Pose& T : scene.views) {
    const RenderedView v = renderer->Render(k, T, {{h, Pose::Identity(), 1}}, DepthOnly()).value();
    out.insert(out.end(), v.depth.data.begin(), v.depth.data.end());
  }
  return out;
}

std::vector<float> ManyViews(const DepthViewsScene& scene, const CameraIntrinsics& k, DepthViewsMethod method,
                             size_t first, size_t count) {
  auto renderer = CreateOffscreenDepthViewRenderer().value();
  const MeshHandle h = renderer->Upload(scene.mesh).value();
  const std::vector<Pose> poses(scene.views.begin() + first, scene.views.begin() + first + count);
  std::vector<float> out;
  const Status s = renderer->RenderDepthViews(k, poses, h, method, &out, DepthOnly());
  EXPECT_TRUE(s.ok()) << s.message();
  return out;
}

TEST(DepthViewsTest, EveryMethodGivesEachViewTheDepthOfItsSingleRender) {
  testing::UseSingleThreadedLlvmpipe();
  const DepthViewsScene& scene = DepthViewsFloor();
  for (int width : {16, 64}) {
    const CameraIntrinsics k = CameraIntrinsics::KinectV1(width, width * 3 / 4);
    const std::vector<float> single = SingleRenders(scene, k);
    size_t returns = 0;
    for (float z : single) returns += z > 0;
    EXPECT_GT(returns, single.size() / 2) << "most pixels see a wall";
    for (DepthViewsMethod m : {DepthViewsMethod::kOnePerDraw, DepthViewsMethod::kAtlas, DepthViewsMethod::kInstanced}) {
      const std::vector<float> many = ManyViews(scene, k, m, 0, scene.views.size());
      ASSERT_EQ(many.size(), single.size());
      size_t coverage = 0, bits = 0;
      double worst = 0.0;
      for (size_t i = 0; i < single.size(); ++i) {
        if ((single[i] > 0) != (many[i] > 0)) ++coverage;
        if (std::memcmp(&single[i], &many[i], sizeof(float)) != 0) ++bits;
        if (single[i] > 0 && many[i] > 0) worst = std::max(worst, std::abs(double(many[i]) - single[i]) / single[i]);
      }
      const std::string what = DepthViewsMethodName(m) + " at " + std::to_string(width);
      std::printf("%s: %zu of %zu pixels differ in coverage, %zu in bits, worst relative depth %.3g\n", what.c_str(),
                  coverage, single.size(), bits, worst);
      if (m == DepthViewsMethod::kOnePerDraw) EXPECT_EQ(bits, 0u) << what;
      EXPECT_EQ(coverage, 0u) << what;
      // A tile's window coordinates are offset by up to the atlas width, and llvmpipe interpolates
      // 1 / w in window coordinates, so the float rounding differs from the single render's (seen:
      // up to 2.4e-4 relative in the atlas, 4.9e-4 instanced). Tolerance 1e-3 relative: under the
      // Kinect model's axial noise at every range (sigma_z / z >= 1.8e-3, renderers/sensors/kinect_model.h).
      EXPECT_LE(worst, 1e-3) << what;
    }
  }
}

// A view's depth depends on its place in the call (its tile), never on the thread: the same call on
// two threads at once gives the bits of the call on this one.
TEST(DepthViewsTest, TheSameCallOnTwoThreadsGivesTheSameBits) {
  testing::UseSingleThreadedLlvmpipe();
  const DepthViewsScene& scene = DepthViewsFloor();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(32, 24);
  const size_t n = scene.views.size();
  for (DepthViewsMethod m : {DepthViewsMethod::kOnePerDraw, DepthViewsMethod::kAtlas, DepthViewsMethod::kInstanced}) {
    const std::vector<float> here = ManyViews(scene, k, m, 0, n);
    std::vector<float> a, b;
    std::thread ta([&] { a = ManyViews(scene, k, m, 0, n); });
    std::thread tb([&] { b = ManyViews(scene, k, m, 0, n); });
    ta.join();
    tb.join();
    ASSERT_EQ(a.size(), here.size());
    ASSERT_EQ(b.size(), here.size());
    EXPECT_EQ(std::memcmp(a.data(), here.data(), a.size() * sizeof(float)), 0) << DepthViewsMethodName(m);
    EXPECT_EQ(std::memcmp(b.data(), here.data(), b.size() * sizeof(float)), 0) << DepthViewsMethodName(m);
  }
}

TEST(DepthViewsTest, BadRequestsAreErrorsAndNoViewsGiveNoDepth) {
  testing::UseSingleThreadedLlvmpipe();
  auto renderer = CreateOffscreenDepthViewRenderer().value();
  const MeshHandle h = renderer->Upload(DepthViewsFloor().mesh).value();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(16, 12);
  std::vector<float> out = {1.0f};
  ASSERT_TRUE(renderer->RenderDepthViews(k, {}, h, DepthViewsMethod::kAtlas, &out).ok());
  EXPECT_TRUE(out.empty());
  Pose bad = Pose::Identity();
  bad.translation().x() = std::nan("");
  const Status s = renderer->RenderDepthViews(k, {Pose::Identity(), bad}, h, DepthViewsMethod::kAtlas, &out);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_NE(s.message().find("T_world_cams[1]"), std::string::npos) << s.message();
  const Status m = renderer->RenderDepthViews(k, {Pose::Identity()}, h + 1, DepthViewsMethod::kInstanced, &out);
  EXPECT_EQ(m.code(), StatusCode::kInvalidInput);
  EXPECT_NE(m.message().find("mesh"), std::string::npos) << m.message();
}

}  // namespace
}  // namespace perceptbench
