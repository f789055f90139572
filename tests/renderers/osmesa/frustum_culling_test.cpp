// View-frustum culling (renderers/osmesa/mesh_chunks.h): the chunking covers a mesh in order, the box
// test is conservative, and renders of a furnished building floor with and without culling are
// identical bit for bit while the culled ones submit a fraction of the floor's triangles.
#include "renderers/osmesa/mesh_chunks.h"

#include <gtest/gtest.h>

#include <cstring>

#include "datasets/procedural/primitives.h"
#include "datasets/worlds/building.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/routes.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

using gl::MakeViewFrustum;
using gl::MeshChunk;
using gl::SplitIntoChunks;

TEST(MeshChunksTest, ChunksCoverEveryTriangleOnceInOrderAndBoundTheirVertices) {
  Mesh mesh;
  for (int i = 0; i < 40; ++i) {  // 40 unit boxes 1 m apart along x: 480 triangles
    Mesh box = procedural::MakeBox(0.5, 0.5, 0.5);
    for (auto& v : box.vertices) v.x() += float(i);
    mesh.Append(box);
  }
  gl::ChunkParams params;
  params.max_triangles = 50;
  const std::vector<MeshChunk> chunks = SplitIntoChunks(mesh, params);
  ASSERT_GT(chunks.size(), 1u);
  int next = 0;
  for (const MeshChunk& c : chunks) {
    EXPECT_EQ(c.first_triangle, next);
    EXPECT_GE(c.triangle_count, 1);
    EXPECT_LE(c.triangle_count, params.max_triangles);
    for (int t = c.first_triangle; t < c.first_triangle + c.triangle_count; ++t) {
      for (int j = 0; j < 3; ++j) EXPECT_TRUE(c.box.contains(mesh.vertices[mesh.triangles[t][j]]));
    }
    // Longest side within 1/16 of the 39.5 m mesh (2.47 m): at most three boxes per chunk.
    EXPECT_LE(c.box.sizes().maxCoeff(), 39.5f / 16 + 1e-5f);
    next += c.triangle_count;
  }
  EXPECT_EQ(next, int(mesh.triangles.size()));
  EXPECT_TRUE(SplitIntoChunks(Mesh{}).empty());
}

TEST(MeshChunksTest, FrustumExcludesBoxesOutsideAndKeepsBoxesThatReachTheImage) {
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(320, 240);
  const gl::ViewFrustum f = MakeViewFrustum(k, 0.1, 10.0);
  auto box = [](Eigen::Vector3f lo, Eigen::Vector3f hi) { return Eigen::AlignedBox3f(lo, hi); };
  EXPECT_FALSE(f.Excludes(box({-0.1f, -0.1f, 1.9f}, {0.1f, 0.1f, 2.1f})));   // on the axis
  EXPECT_TRUE(f.Excludes(box({-0.1f, -0.1f, -2.1f}, {0.1f, 0.1f, -1.9f})));  // behind the camera
  EXPECT_TRUE(f.Excludes(box({-0.1f, -0.1f, 10.5f}, {0.1f, 0.1f, 11.0f})));  // beyond z_far
  EXPECT_TRUE(f.Excludes(box({-0.1f, -0.1f, 0.01f}, {0.1f, 0.1f, 0.05f})));  // before z_near
  // At z = 2 m the image spans x in [-(cx + 0.5) z / fx, (W - cx - 0.5) z / fx], about +-1.1 m.
  const float left = float(-(k.cx + 0.5) * 2.0 / k.fx);
  EXPECT_TRUE(f.Excludes(box({left - 0.5f, -0.1f, 2.0f}, {left - 0.05f, 0.1f, 2.0f})));
  EXPECT_FALSE(f.Excludes(box({left - 0.5f, -0.1f, 2.0f}, {left + 0.05f, 0.1f, 2.0f})));  // straddles
  EXPECT_FALSE(f.Excludes(box({-5, -5, -5}, {5, 5, 5})));  // holds the camera
  // The same box seen from a camera turned around (model frame = camera frame rotated 180 deg about y).
  Eigen::Isometry3d T_cam_model = Eigen::Isometry3d::Identity();
  T_cam_model.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(f.ToModelFrame(T_cam_model).Excludes(box({-0.1f, -0.1f, 1.9f}, {0.1f, 0.1f, 2.1f})));
  EXPECT_FALSE(f.ToModelFrame(T_cam_model).Excludes(box({-0.1f, -0.1f, -2.1f}, {0.1f, 0.1f, -1.9f})));
}

// One furnished floor (the speed benchmark's scene), its one-mesh export and views of it: along the
// route through its rooms, and from outside looking in.
struct FloorScene {
  Mesh mesh;
  std::vector<Pose> views;
};

const FloorScene& Floor() {
  static const FloorScene scene = [] {
    worlds::BuildingParams params;
    params.num_floors = 1;
    const worlds::Building b = worlds::GenerateBuilding(params, 3).value();
    FloorScene s;
    s.mesh = worlds::BuildingMesh(b);
    const Trajectory route =
        worlds::MakeRouteTrajectory(b, 0, worlds::RoomTour(b, 0), worlds::RouteParams{}, 1).value();
    for (size_t i = 0; i < route.size(); i += route.size() / 12) s.views.push_back(route[i].pose());
    Eigen::AlignedBox3f box;
    for (const auto& v : s.mesh.vertices) box.extend(v);
    const Eigen::Vector3d c = box.center().cast<double>();
    s.views.push_back(LookAt(c + Eigen::Vector3d(0, -20, 8), c, Eigen::Vector3d::UnitZ()));  // all of it
    s.views.push_back(LookAt(c + Eigen::Vector3d(3, 0, 12), c, Eigen::Vector3d::UnitY()));   // from above
    return s;
  }();
  return scene;
}

template <class Image>
bool SameBytes(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.data.size() == b.data.size() &&
         std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(a.data[0])) == 0;
}

TEST(FrustumCullingTest, CulledRendersOfABuildingFloorEqualUnculledBitForBit) {
  testing::UseSingleThreadedLlvmpipe();
  OsmesaOptions plain_options;
  plain_options.frustum_culling = false;
  auto culled = CreateOsmesaRenderer().value();
  auto plain = CreateOsmesaRenderer(plain_options).value();
  const FloorScene& scene = Floor();
  ASSERT_GT(scene.mesh.triangles.size(), 20000u);
  const MeshHandle hc = culled->Upload(scene.mesh).value(), hp = plain->Upload(scene.mesh).value();
  RenderOptions options;
  options.normals = true;
  options.z_far_m = 30.0;
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  double inside_fraction_sum = 0;
  int inside_views = 0, covered_pixels = 0;
  for (size_t i = 0; i < scene.views.size(); ++i) {
    const RenderedView a = culled->Render(k, scene.views[i], {{hc, Pose::Identity(), 7}}, options).value();
    const RenderStats stats = culled->LastRenderStats();
    const RenderedView b = plain->Render(k, scene.views[i], {{hp, Pose::Identity(), 7}}, options).value();
    EXPECT_EQ(plain->LastRenderStats().triangles_submitted, int64_t(scene.mesh.triangles.size()));
    EXPECT_TRUE(SameBytes(a.depth, b.depth)) << "view " << i;
    EXPECT_TRUE(SameBytes(a.rgb, b.rgb)) << "view " << i;
    EXPECT_TRUE(SameBytes(a.mask, b.mask)) << "view " << i;
    EXPECT_TRUE(SameBytes(a.normals, b.normals)) << "view " << i;
    for (float z : a.depth.data) covered_pixels += z > 0;
    if (i + 2 < scene.views.size()) {  // a route view: inside the floor
      inside_fraction_sum += double(stats.triangles_submitted) / stats.triangles_total;
      ++inside_views;
    } else {  // the whole floor is in view
      EXPECT_GT(stats.triangles_submitted, stats.triangles_total / 2) << "view " << i;
    }
  }
  EXPECT_GT(covered_pixels, int(scene.views.size()) * k.width * k.height / 2);
  // Inside, a view's frustum meets a few of the floor's rooms.
  EXPECT_LT(inside_fraction_sum / inside_views, 0.5);
}

TEST(FrustumCullingTest, ItemsOutsideTheViewAreSkippedAndTheRestDrawnAsUnculled) {
  testing::UseSingleThreadedLlvmpipe();
  OsmesaOptions plain_options;
  plain_options.frustum_culling = false;
  auto culled = CreateOsmesaRenderer().value();
  auto plain = CreateOsmesaRenderer(plain_options).value();
  const Mesh ball = procedural::MakeIcosphere(0.1, 3);
  const MeshHandle hc = culled->Upload(ball).value(), hp = plain->Upload(ball).value();
  std::vector<RenderItem> items_c, items_p;
  for (int i = 0; i < 10; ++i) {  // balls along x at z = 1.5 m; the 57 degree view holds the middle ones
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(-2.25 + 0.5 * i, 0, 1.5);
    items_c.push_back({hc, T, uint16_t(i + 1)});
    items_p.push_back({hp, T, uint16_t(i + 1)});
  }
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  const RenderedView a = culled->Render(k, Pose::Identity(), items_c).value();
  const RenderedView b = plain->Render(k, Pose::Identity(), items_p).value();
  EXPECT_TRUE(SameBytes(a.depth, b.depth));
  EXPECT_TRUE(SameBytes(a.rgb, b.rgb));
  EXPECT_TRUE(SameBytes(a.mask, b.mask));
  const RenderStats stats = culled->LastRenderStats();
  EXPECT_EQ(stats.items_drawn, 4);  // x = -0.75 .. 0.75 (the image's half width at 1.5 m is ~0.9 m)
  EXPECT_EQ(stats.triangles_submitted, 4 * int64_t(ball.triangles.size()));
  EXPECT_EQ(plain->LastRenderStats().items_drawn, 10);
}

}  // namespace
}  // namespace perceptbench
