// Real OSMesa renders checked against analytic geometry and exact ray/mesh intersections.
#include "renderers/osmesa/osmesa_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "datasets/procedural/primitives.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

using procedural::MakeBox;
using procedural::MakeIcosphere;
using procedural::MakePlane;

constexpr double kDepthTol = 0.5e-3;  // metres, issue #3 "within 0.5 mm at 1 m"

Pose Translation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Unit ray through the centre of pixel (u, v), camera frame.
Eigen::Vector3d PixelRay(const CameraIntrinsics& k, int u, int v) {
  return Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).normalized();
}

// Quad in the z = 0 plane with corners (x0, y0)-(x1, y1), optional colours and uvs (OBJ convention).
Mesh MakeQuad(double x0, double y0, double x1, double y1) {
  Mesh m;
  m.vertices = {{float(x0), float(y0), 0}, {float(x1), float(y0), 0}, {float(x1), float(y1), 0}, {float(x0), float(y1), 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

class OsmesaRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    renderer_ = testing::MakeRenderer();
    ASSERT_NE(renderer_, nullptr);
  }
  MeshHandle Upload(const Mesh& m) {
    auto h = renderer_->Upload(m);
    EXPECT_TRUE(h.ok()) << h.status().message();
    return h.ok() ? *h : -1;
  }
  RenderedView RenderOrDie(const CameraIntrinsics& k, const std::vector<RenderItem>& items,
                           const RenderOptions& options = {}, const Pose& T_world_cam = Pose::Identity()) {
    auto view = renderer_->Render(k, T_world_cam, items, options);
    EXPECT_TRUE(view.ok()) << view.status().message();
    return view.ok() ? std::move(view).value() : RenderedView{};
  }
  std::unique_ptr<Renderer> renderer_;
};

TEST_F(OsmesaRendererTest, DescriptionNamesBackendAndGlStrings) {
  const std::string d = renderer_->Description();
  EXPECT_EQ(d.rfind("osmesa (", 0), 0u) << d;
  EXPECT_NE(d.find("Mesa"), std::string::npos) << d;
  RecordProperty("gl", d);
}

TEST_F(OsmesaRendererTest, PlaneFacingCameraAt1mHasDepth1EverywhereAndOutputsSized) {
  const MeshHandle plane = Upload(MakePlane(3.0, 3.0));
  const CameraIntrinsics k;  // Kinect v1, 640x480
  RenderOptions opt;
  opt.normals = true;
  const RenderedView view = RenderOrDie(k, {{plane, Translation(0, 0, 1.0), 1}}, opt);
  ASSERT_EQ(view.depth.width, 640);
  ASSERT_EQ(view.depth.height, 480);
  EXPECT_EQ(view.rgb.data.size(), 640u * 480 * 3);
  EXPECT_EQ(view.mask.data.size(), 640u * 480);
  EXPECT_EQ(view.normals.data.size(), 640u * 480 * 3);
  double max_err = 0;
  for (float z : view.depth.data) max_err = std::max(max_err, std::abs(z - 1.0));
  EXPECT_LT(max_err, kDepthTol);
  EXPECT_LT(max_err, 1e-5) << "a fronto-parallel plane should be exact to float precision";
  // Camera-frame normal faces the camera.
  EXPECT_NEAR(view.normals.at(320, 240, 2), -1.0f, 1e-5f);
  EXPECT_NEAR(view.normals.at(0, 0, 0), 0.0f, 1e-5f);
}

TEST_F(OsmesaRendererTest, TiltedPlaneMatchesAnalyticRayDistance) {
  const MeshHandle plane = Upload(MakePlane(4.0, 4.0));
  CameraIntrinsics k;
  Pose T = Translation(0.02, -0.01, 1.0);
  T.linear() = Eigen::AngleAxisd(40.0 * M_PI / 180.0, Eigen::Vector3d(1, 0.3, 0).normalized()).toRotationMatrix();
  const RenderedView view = RenderOrDie(k, {{plane, T, 1}});
  const Eigen::Vector3d n = T.linear().col(2), c = T.translation();
  double max_err = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d = PixelRay(k, u, v);
      const double t = n.dot(c) / n.dot(d);  // analytic ray distance to the plane
      const float z = view.depth.at(u, v);
      ASSERT_GT(z, 0.0f) << u << "," << v;
      const double ray_dist = z / d.z();  // rendered depth as a distance along the ray
      max_err = std::max(max_err, std::abs(ray_dist - t));
    }
  }
  EXPECT_LT(max_err, kDepthTol);
  RecordProperty("max_error_m", std::to_string(max_err));
}

TEST_F(OsmesaRendererTest, SphereDepthMatchesAnalyticAndMeshRayIntersection) {
  const double r = 0.1;
  const Mesh sphere = MakeIcosphere(r, 5);  // faceting sagitta ~0.015 mm at this level
  const MeshHandle h = Upload(sphere);
  const CameraIntrinsics k;
  const Eigen::Vector3d c(0.05, -0.03, 1.0);
  const RenderedView view = RenderOrDie(k, {{h, Translation(c.x(), c.y(), c.z()), 1}});
  double max_err = 0, max_mesh_err = 0;
  int compared = 0, mesh_compared = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d = PixelRay(k, u, v);
      const double b = d.dot(c), miss2 = c.squaredNorm() - b * b;  // squared ray-to-centre distance
      const float z = view.depth.at(u, v);
      const double margin = 1.5e-3;  // skip pixels whose ray grazes the silhouette
      if (miss2 > (r + margin) * (r + margin)) {
        EXPECT_EQ(z, 0.0f) << u << "," << v;
        continue;
      }
      if (miss2 > (r - margin) * (r - margin)) continue;
      ASSERT_GT(z, 0.0f) << u << "," << v;
      const double t = b - std::sqrt(r * r - miss2);
      max_err = std::max(max_err, std::abs(z / d.z() - t));
      ++compared;
      if (u % 6 == 0 && v % 6 == 0) {  // exact intersection with the mesh itself (subsampled: O(triangles))
        const auto tm = testing::RayMesh(sphere, -c, d);
        ASSERT_TRUE(tm.has_value());
        max_mesh_err = std::max(max_mesh_err, std::abs(z / d.z() - *tm));
        ++mesh_compared;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(mesh_compared, 30);
  EXPECT_LT(max_err, kDepthTol);
  EXPECT_LT(max_mesh_err, 2e-5) << "depth should be exact to the mesh up to float precision";
  RecordProperty("max_error_m", std::to_string(max_err));
  RecordProperty("max_mesh_error_m", std::to_string(max_mesh_err));
}

TEST_F(OsmesaRendererTest, RotatedBoxDepthMatchesAnalyticSlabs) {
  const Eigen::Vector3d half(0.15, 0.1, 0.125);
  const Mesh box = MakeBox(2 * half.x(), 2 * half.y(), 2 * half.z());
  const MeshHandle h = Upload(box);
  CameraIntrinsics k;
  k.width = 333;  // odd size and off-centre principal point
  k.height = 217;
  k.fx = 300;
  k.fy = 310;
  k.cx = 150.3;
  k.cy = 120.7;
  Pose T = Translation(-0.05, 0.02, 1.0);
  T.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0.2).normalized()).toRotationMatrix();
  const RenderedView view = RenderOrDie(k, {{h, T, 1}});
  const Pose T_obj_cam = T.inverse();
  auto slab = [&](int u, int v) -> std::optional<double> {
    const Eigen::Vector3d o = T_obj_cam.translation(), d = T_obj_cam.linear() * PixelRay(k, u, v);
    double t0 = -1e9, t1 = 1e9;
    for (int a = 0; a < 3; ++a) {
      const double ta = (-half[a] - o[a]) / d[a], tb = (half[a] - o[a]) / d[a];
      t0 = std::max(t0, std::min(ta, tb));
      t1 = std::min(t1, std::max(ta, tb));
    }
    if (t0 > t1 || t0 <= 0) return std::nullopt;
    return t0;
  };
  double max_err = 0;
  int both = 0, mismatched = 0, mismatched_inside = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const auto t = slab(u, v);
      const float z = view.depth.at(u, v);
      if (t.has_value() != (z > 0)) {
        ++mismatched;
        // A hit/miss disagreement is allowed only on the silhouette (a neighbour differs analytically).
        bool edge = false;
        for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          edge |= slab(u + du, v + dv).has_value() != t.has_value();
        }
        if (!edge) ++mismatched_inside;
        continue;
      }
      if (!t) continue;
      ++both;
      max_err = std::max(max_err, std::abs(z / PixelRay(k, u, v).z() - *t));
    }
  }
  EXPECT_GT(both, 2000);
  EXPECT_EQ(mismatched_inside, 0) << mismatched << " silhouette mismatches";
  EXPECT_LT(max_err, kDepthTol);
  RecordProperty("max_error_m", std::to_string(max_err));
}

TEST_F(OsmesaRendererTest, PixelCentresAtIntegerCoordinatesAndRowsTopDown) {
  // Half-planes x >= 0 and y >= 0 (camera frame) at 1 m: with cx = 319.5 the edge falls between
  // columns 319 and 320; with cy = 239.5 between rows 239 and 240, and image y points down.
  const MeshHandle right = Upload(MakeQuad(0.0, -2.0, 3.0, 2.0));
  const MeshHandle lower = Upload(MakeQuad(-2.0, 0.0, 2.0, 3.0));
  const CameraIntrinsics k;
  const RenderedView vr = RenderOrDie(k, {{right, Translation(0, 0, 1), 1}});
  const RenderedView vl = RenderOrDie(k, {{lower, Translation(0, 0, 1), 1}});
  for (int v = 0; v < k.height; ++v) {
    EXPECT_EQ(vr.depth.at(319, v), 0.0f) << v;
    EXPECT_GT(vr.depth.at(320, v), 0.0f) << v;
  }
  for (int u = 0; u < k.width; ++u) {
    EXPECT_EQ(vl.depth.at(u, 239), 0.0f) << u;
    EXPECT_GT(vl.depth.at(u, 240), 0.0f) << u;
    EXPECT_EQ(vl.depth.at(u, 0), 0.0f) << u;
  }
  // A non-integer principal point moves the edge with it: u >= 300.3 -> first lit column is 301.
  CameraIntrinsics k2 = k;
  k2.cx = 300.3;
  const RenderedView v2 = RenderOrDie(k2, {{right, Translation(0, 0, 1), 1}});
  EXPECT_EQ(v2.depth.at(300, 100), 0.0f);
  EXPECT_GT(v2.depth.at(301, 100), 0.0f);
}

TEST_F(OsmesaRendererTest, MaskHoldsInstanceIdsWithOcclusion) {
  const MeshHandle box = Upload(MakeBox(0.1, 0.1, 0.1));
  const CameraIntrinsics k;
  const std::vector<RenderItem> items = {
      {box, Translation(-0.15, 0, 1.0), 3},
      {box, Translation(0.15, 0, 1.0), 7},
      {box, Translation(0.08, 0, 0.8), 9},    // in front of id 7, covering part of it
      {box, Translation(0, 0.2, 1.0), 0},     // id 0: occludes, not in the mask
  };
  const RenderedView view = RenderOrDie(k, items);
  auto pixel = [&](double x, double y, double z) { return k.Project({x, y, z}); };
  const Eigen::Vector2d p3 = pixel(-0.15, 0, 0.95), p9 = pixel(0.08, 0, 0.75), p0 = pixel(0, 0.2, 0.95);
  const Eigen::Vector2d p7 = pixel(0.19, 0, 0.95);  // right edge of 7, not covered by 9
  EXPECT_EQ(view.mask.at(int(std::lround(p3.x())), int(std::lround(p3.y()))), 3);
  EXPECT_EQ(view.mask.at(int(std::lround(p9.x())), int(std::lround(p9.y()))), 9);
  EXPECT_EQ(view.mask.at(int(std::lround(p7.x())), int(std::lround(p7.y()))), 7);
  EXPECT_EQ(view.mask.at(int(std::lround(p0.x())), int(std::lround(p0.y()))), 0);
  EXPECT_GT(view.depth.at(int(std::lround(p0.x())), int(std::lround(p0.y()))), 0.0f);
  EXPECT_NEAR(view.depth.at(int(std::lround(p9.x())), int(std::lround(p9.y()))), 0.75f, 1e-4f);
  int n3 = 0, n7 = 0, n9 = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const uint16_t id = view.mask.at(u, v);
      const bool in_id0 = std::abs(u - p0.x()) < 40 && std::abs(v - p0.y()) < 40;
      if (!in_id0) {
        EXPECT_EQ(id != 0, view.depth.at(u, v) > 0) << u << "," << v;
      }
      n3 += id == 3;
      n7 += id == 7;
      n9 += id == 9;
    }
  }
  EXPECT_GT(n3, 2000);
  EXPECT_GT(n9, n3);  // closer, so larger
  EXPECT_GT(n7, 100);
  EXPECT_LT(n7, n3);  // partly hidden behind 9
}

TEST_F(OsmesaRendererTest, RgbFromVertexColoursWithLambertShading) {
  Mesh quad = MakeQuad(-0.2, -0.2, 0.2, 0.2);
  quad.colors.assign(4, Eigen::Vector3f(1.0f, 0.5f, 0.25f));
  const MeshHandle h = Upload(quad);
  const CameraIntrinsics k;
  RenderOptions opt;
  opt.light_dir_cam = Eigen::Vector3f(0, 0, 1);  // from the camera into the scene: full shading
  opt.background_rgb = Eigen::Vector3f(0, 0, 1);
  const RenderedView lit = RenderOrDie(k, {{h, Translation(0, 0, 1), 1}}, opt);
  EXPECT_NEAR(lit.rgb.at(320, 240, 0), 255, 1);
  EXPECT_NEAR(lit.rgb.at(320, 240, 1), 128, 1);
  EXPECT_NEAR(lit.rgb.at(320, 240, 2), 64, 1);
  EXPECT_EQ(lit.rgb.at(0, 0, 0), 0);  // background
  EXPECT_EQ(lit.rgb.at(0, 0, 2), 255);
  opt.light_dir_cam = Eigen::Vector3f(1, 0, 0);  // grazing: ambient only
  const RenderedView grazing = RenderOrDie(k, {{h, Translation(0, 0, 1), 1}}, opt);
  EXPECT_NEAR(grazing.rgb.at(320, 240, 0), 255 * opt.ambient, 1);
  // A mesh without colours is grey 0.8.
  const MeshHandle grey = Upload(MakeQuad(-0.2, -0.2, 0.2, 0.2));
  opt.light_dir_cam = Eigen::Vector3f(0, 0, 1);
  const RenderedView g = RenderOrDie(k, {{grey, Translation(0, 0, 1), 1}}, opt);
  EXPECT_NEAR(g.rgb.at(320, 240, 1), 204, 1);
}

TEST_F(OsmesaRendererTest, TextureFollowsObjConventionWithVUp) {
  // 2x2 texture, image row 0 on top: red green / blue white.
  auto tex = std::make_shared<RgbImage>(2, 2, 3);
  const uint8_t colours[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
  for (int i = 0; i < 4; ++i) {
    for (int c = 0; c < 3; ++c) tex->at(i % 2, i / 2, c) = colours[i][c];
  }
  Mesh quad = MakeQuad(-0.2, -0.2, 0.2, 0.2);
  quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // OBJ: v = 1 at the image's top row
  quad.texture = tex;
  // Camera at +z looking down -z with object +y up: image top = object +y.
  const Pose T_world_cam = LookAt({0, 0, 1}, {0, 0, 0}, {0, 1, 0});
  const MeshHandle h = Upload(quad);
  RenderOptions opt;
  opt.light_dir_cam = Eigen::Vector3f(0, 0, 1);
  const CameraIntrinsics k;
  const RenderedView view = RenderOrDie(k, {{h, Pose::Identity(), 1}}, opt, T_world_cam);
  auto at = [&](double x, double y) {
    const Eigen::Vector3d p = T_world_cam.inverse() * Eigen::Vector3d(x, y, 0);
    const Eigen::Vector2d uv = k.Project(p);
    const int u = int(std::lround(uv.x())), v = int(std::lround(uv.y()));
    return Eigen::Vector3i(view.rgb.at(u, v, 0), view.rgb.at(u, v, 1), view.rgb.at(u, v, 2));
  };
  EXPECT_EQ(at(-0.1, 0.1), Eigen::Vector3i(255, 0, 0));    // top-left
  EXPECT_EQ(at(0.1, 0.1), Eigen::Vector3i(0, 255, 0));     // top-right
  EXPECT_EQ(at(-0.1, -0.1), Eigen::Vector3i(0, 0, 255));   // bottom-left
  EXPECT_EQ(at(0.1, -0.1), Eigen::Vector3i(255, 255, 255));
}

TEST_F(OsmesaRendererTest, NormalsAreCameraFrameAndFaceTheCamera) {
  const double r = 0.1;
  const MeshHandle sphere = Upload(MakeIcosphere(r, 4));
  const MeshHandle quad = Upload(MakeQuad(-0.5, -0.5, 0.5, 0.5));  // no normals: face normal from derivatives
  const CameraIntrinsics k;
  RenderOptions opt;
  opt.normals = true;
  const Eigen::Vector3d c(0, 0, 0.8);
  Pose tilted = Translation(0, 0, 1.5);
  tilted.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const RenderedView view = RenderOrDie(k, {{sphere, Translation(0, 0, 0.8), 1}, {quad, tilted, 2}}, opt);
  double max_sphere = 0, max_quad = 0;
  const Eigen::Vector3d quad_n = -tilted.linear().col(2);  // +z of the quad points away from the camera
  ASSERT_LT(quad_n.z(), 0);
  for (int v = 0; v < k.height; v += 3) {
    for (int u = 0; u < k.width; u += 3) {
      const float z = view.depth.at(u, v);
      const Eigen::Vector3d n(view.normals.at(u, v, 0), view.normals.at(u, v, 1), view.normals.at(u, v, 2));
      if (z == 0) {
        EXPECT_EQ(n.norm(), 0.0);
        continue;
      }
      EXPECT_NEAR(n.norm(), 1.0, 1e-4);
      const Eigen::Vector3d p = k.Unproject(u, v, z);
      if (view.mask.at(u, v) == 1) {
        if (((p - c).normalized()).dot(-p.normalized()) < 0.3) continue;  // skip the grazing rim
        max_sphere = std::max(max_sphere, (n - (p - c).normalized()).norm());
      } else {
        max_quad = std::max(max_quad, (n - quad_n).norm());
      }
    }
  }
  EXPECT_LT(max_sphere, 0.01);
  EXPECT_LT(max_quad, 1e-3);
}

TEST_F(OsmesaRendererTest, DepthOutsideNearFarIsNoReturn) {
  const MeshHandle plane = Upload(MakePlane(3, 3));
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  RenderOptions opt;
  opt.z_far_m = 0.9;
  for (float z : RenderOrDie(k, {{plane, Translation(0, 0, 1), 1}}, opt).depth.data) ASSERT_EQ(z, 0.0f);
  opt.z_far_m = 20;
  opt.z_near_m = 1.1;
  for (float z : RenderOrDie(k, {{plane, Translation(0, 0, 1), 1}}, opt).depth.data) ASSERT_EQ(z, 0.0f);
  opt.z_near_m = 0.05;
  const RenderedView ok = RenderOrDie(k, {{plane, Translation(0, 0, 1), 1}}, opt);
  EXPECT_NEAR(ok.depth.at(80, 60), 1.0f, 1e-5f);
  EXPECT_EQ(RenderOrDie(k, {}, opt).depth.data, std::vector<float>(160 * 120, 0.0f));  // empty scene
}

TEST_F(OsmesaRendererTest, AnyResolutionAndResizeKeepResultsIdentical) {
  const MeshHandle sphere = Upload(MakeIcosphere(0.1, 3));
  const std::vector<RenderItem> items = {{sphere, Translation(0, 0, 0.6), 1}};
  const RenderedView first = RenderOrDie(CameraIntrinsics(), items);
  for (auto [w, h] : {std::pair{1, 1}, {7, 5}, {150, 150}, {1280, 960}}) {
    const RenderedView v = RenderOrDie(CameraIntrinsics::KinectV1(w, h), items);
    ASSERT_EQ(v.depth.width, w);
    ASSERT_EQ(v.depth.height, h);
    const int cu = (w - 1) / 2, cv = (h - 1) / 2;
    EXPECT_NEAR(v.depth.at(cu, cv), 0.5f, 2e-3f) << w << "x" << h;  // front of the sphere
  }
  const RenderedView again = RenderOrDie(CameraIntrinsics(), items);
  EXPECT_EQ(first.depth.data, again.depth.data);
  EXPECT_EQ(first.rgb.data, again.rgb.data);
  EXPECT_EQ(first.mask.data, again.mask.data);
}

TEST_F(OsmesaRendererTest, BadInputReturnsStatus) {
  const MeshHandle box = Upload(MakeBox(0.1, 0.1, 0.1));
  const CameraIntrinsics k;
  auto code = [&](const CameraIntrinsics& kk, const std::vector<RenderItem>& items, const RenderOptions& o = {},
                  const Pose& T = Pose::Identity()) {
    auto r = renderer_->Render(kk, T, items, o);
    return r.ok() ? StatusCode::kOk : r.status().code();
  };
  EXPECT_EQ(code(k, {{box + 1, Translation(0, 0, 1), 1}}), StatusCode::kInvalidInput);
  EXPECT_EQ(code(k, {{-1, Translation(0, 0, 1), 1}}), StatusCode::kInvalidInput);
  CameraIntrinsics bad = k;
  bad.width = 0;
  EXPECT_EQ(code(bad, {}), StatusCode::kInvalidInput);
  bad = k;
  bad.height = -3;
  EXPECT_EQ(code(bad, {}), StatusCode::kInvalidInput);
  bad = k;
  bad.width = 100000;  // beyond GL_MAX_VIEWPORT_DIMS (16384 on llvmpipe)
  auto big = renderer_->Render(bad, Pose::Identity(), {});
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.status().message().find("width/height"), std::string::npos) << big.status().message();
  bad = k;
  bad.fx = 0;
  EXPECT_EQ(code(bad, {}), StatusCode::kInvalidInput);
  RenderOptions opt;
  opt.z_near_m = 2.0;
  opt.z_far_m = 1.0;
  EXPECT_EQ(code(k, {}, opt), StatusCode::kInvalidInput);
  Pose nan_pose = Pose::Identity();
  nan_pose.translation().x() = std::nan("");
  EXPECT_EQ(code(k, {}, {}, nan_pose), StatusCode::kInvalidInput);
  EXPECT_EQ(code(k, {{box, nan_pose, 1}}), StatusCode::kInvalidInput);

  Mesh broken = MakeBox(0.1, 0.1, 0.1);
  broken.triangles.push_back({0, 1, 99});
  EXPECT_EQ(renderer_->Upload(broken).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(renderer_->Upload(Mesh{}).status().code(), StatusCode::kInvalidInput);
  Mesh bad_texture = MakeQuad(0, 0, 1, 1);
  bad_texture.uvs.assign(4, Eigen::Vector2f::Zero());
  bad_texture.texture = std::make_shared<RgbImage>();
  EXPECT_EQ(renderer_->Upload(bad_texture).status().code(), StatusCode::kInvalidInput);
  // The renderer still works after the errors.
  EXPECT_TRUE(renderer_->Render(k, Pose::Identity(), {{box, Translation(0, 0, 1), 1}}).ok());
  OsmesaOptions old_gl;
  old_gl.gl_major = 2;
  EXPECT_EQ(CreateOsmesaRenderer(old_gl).status().code(), StatusCode::kInvalidInput);
}

TEST(OsmesaRendererCullingTest, BackFaceCullingIsLosslessForClosedMeshesAndDropsPlanesSeenFromBehind) {
  testing::UseSingleThreadedLlvmpipe();
  OsmesaOptions cull;
  cull.cull_back_faces = true;
  auto culled = CreateOsmesaRenderer(cull);
  ASSERT_TRUE(culled.ok()) << culled.status().message();
  EXPECT_NE((*culled)->Description().find("back faces culled"), std::string::npos);
  auto plain = testing::MakeRenderer();
  ASSERT_NE(plain, nullptr);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(320, 240);
  Pose T_box = Translation(0.1, 0, 0.9);
  T_box.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  auto render = [&](Renderer& r, const Mesh& m, const Pose& T) {
    const MeshHandle h = r.Upload(m).value();
    return r.Render(k, Pose::Identity(), {{h, T, 1}}).value();
  };
  for (const Mesh& m : {MakeIcosphere(0.1, 3), MakeBox(0.2, 0.1, 0.15)}) {
    const RenderedView a = render(**culled, m, T_box), b = render(*plain, m, T_box);
    EXPECT_EQ(a.depth.data, b.depth.data);
    EXPECT_EQ(a.rgb.data, b.rgb.data);
  }
  // MakePlane's normal is +z: at z = 1 in front of the camera it faces away and is culled.
  const RenderedView back = render(**culled, MakePlane(1, 1), Translation(0, 0, 1));
  EXPECT_EQ(back.depth.at(160, 120), 0.0f);
  Pose flipped = Translation(0, 0, 1);
  flipped.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(render(**culled, MakePlane(1, 1), flipped).depth.at(160, 120), 1.0f, 1e-5f);
}

// Renders a fixed scene with a fresh renderer on the calling thread.
std::vector<RenderedView> RenderScene() {
  std::vector<RenderedView> out;
  auto r = testing::MakeRenderer();
  if (!r) return out;
  const MeshHandle sphere = r->Upload(MakeIcosphere(0.1, 4)).value();
  Mesh box = MakeBox(0.2, 0.1, 0.15);
  box.colors.assign(box.vertices.size(), Eigen::Vector3f(0.2f, 0.7f, 0.3f));
  const MeshHandle b = r->Upload(box).value();
  RenderOptions opt;
  opt.normals = true;
  for (int i = 0; i < 4; ++i) {
    Pose T = Translation(0.1, 0.0, 1.0);
    T.linear() = Eigen::AngleAxisd(0.4 * i, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
    auto view = r->Render(CameraIntrinsics(), Pose::Identity(),
                          {{sphere, Translation(-0.1, 0.05, 0.9 + 0.05 * i), 1}, {b, T, 2}}, opt);
    EXPECT_TRUE(view.ok()) << view.status().message();
    if (view.ok()) out.push_back(std::move(view).value());
  }
  return out;
}

void ExpectSameViews(const std::vector<RenderedView>& a, const std::vector<RenderedView>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].depth.data, b[i].depth.data) << i;
    EXPECT_EQ(a[i].rgb.data, b[i].rgb.data) << i;
    EXPECT_EQ(a[i].mask.data, b[i].mask.data) << i;
    EXPECT_EQ(a[i].normals.data, b[i].normals.data) << i;
  }
}

TEST(OsmesaRendererThreadsTest, TwoRenderersInTwoThreadsGiveIdenticalImages) {
  testing::UseSingleThreadedLlvmpipe();
  const std::vector<RenderedView> reference = RenderScene();
  ASSERT_EQ(reference.size(), 4u);
  std::vector<RenderedView> a, b;
  std::thread ta([&] { a = RenderScene(); });
  std::thread tb([&] { b = RenderScene(); });
  ta.join();
  tb.join();
  ExpectSameViews(reference, a);
  ExpectSameViews(reference, b);
}

TEST(OsmesaRendererThreadsTest, InterleavedRenderersOnOneThreadKeepTheirOwnMeshes) {
  auto r1 = testing::MakeRenderer();
  auto r2 = testing::MakeRenderer();
  ASSERT_TRUE(r1 && r2);
  const MeshHandle h1 = r1->Upload(MakeBox(0.1, 0.1, 0.1)).value();
  const MeshHandle h2 = r2->Upload(MakeIcosphere(0.05, 3)).value();
  ASSERT_EQ(h1, 0);
  ASSERT_EQ(h2, 0);  // same handle value, different meshes
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  const auto v1 = r1->Render(k, Pose::Identity(), {{h1, Translation(0, 0, 1), 1}}).value();
  const auto v2 = r2->Render(k, Pose::Identity(), {{h2, Translation(0, 0, 1), 1}}).value();
  const auto v1b = r1->Render(k, Pose::Identity(), {{h1, Translation(0, 0, 1), 1}}).value();
  EXPECT_EQ(v1.depth.data, v1b.depth.data);
  EXPECT_NEAR(v1.depth.at(80, 60), 0.95f, 1e-4f);
  EXPECT_NEAR(v2.depth.at(80, 60), 0.95f, 1e-3f);
  int n1 = 0, n2 = 0;
  for (size_t i = 0; i < v1.depth.data.size(); ++i) {
    n1 += v1.depth.data[i] > 0;
    n2 += v2.depth.data[i] > 0;
  }
  EXPECT_GT(n1, n2);  // a 10 cm box face (0.01 m^2) vs a 5 cm-radius disc (0.0079 m^2)
}

}  // namespace
}  // namespace perceptbench
