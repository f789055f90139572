#include "renderers/views/organized_cloud.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>

#include "datasets/procedural/primitives.h"
#include "renderers/views/unproject.h"
#include "renderers/views/view_sampling.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

constexpr double kSurfaceTol = 1e-3;  // metres, issue #3 "unprojected points within 1 mm of the mesh surface"

// Distance from p to the surface of an axis-aligned box with half sizes h (object frame).
double BoxSurfaceDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return std::abs(outside + inside);
}

TEST(OrganizedCloudTest, UnprojectedPointsLieOnTheMeshSurfaceFromEveryView) {
  auto renderer = testing::MakeRenderer();
  ASSERT_NE(renderer, nullptr);
  const double r = 0.08;
  const Eigen::Vector3d half(0.05, 0.04, 0.03);
  const MeshHandle sphere = renderer->Upload(procedural::MakeIcosphere(r, 5)).value();
  const MeshHandle box = renderer->Upload(procedural::MakeBox(2 * half.x(), 2 * half.y(), 2 * half.z())).value();
  ViewSamplingParams vp;
  vp.kind = ViewKind::kIcosahedronVertices;
  vp.subdivision_level = 0;  // 12 views
  vp.radius_m = 0.7;
  CameraIntrinsics k = CameraIntrinsics::KinectV1(320, 240);
  k.cx = 150.2;  // off-centre principal point
  const Pose T_world_box = [] {
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(0.0, 0.12, 0.0);
    T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    return T;
  }();
  double max_sphere = 0, max_box = 0;
  size_t points = 0;
  const std::vector<Pose> poses = SampleViews(vp).value();
  for (const Pose& T_world_cam : poses) {
    const auto view = renderer->Render(k, T_world_cam, {{sphere, Pose::Identity(), 1}, {box, T_world_box, 2}});
    ASSERT_TRUE(view.ok()) << view.status().message();
    std::vector<int> pixels;
    const auto pts = UnprojectValid(*view, &pixels);
    ASSERT_EQ(pts.size(), pixels.size());
    points += pts.size();
    for (size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3d p_world = T_world_cam * pts[i].cast<double>();
      const uint16_t id = view->mask.data[pixels[i]];
      ASSERT_EQ(view->depth.data[pixels[i]], pts[i].z());
      if (id == 1) {
        max_sphere = std::max(max_sphere, std::abs(p_world.norm() - r));
      } else {
        ASSERT_EQ(id, 2);
        max_box = std::max(max_box, BoxSurfaceDistance(T_world_box.inverse() * p_world, half));
      }
    }
  }
  EXPECT_GT(points, 12u * 1000);
  EXPECT_LT(max_sphere, kSurfaceTol);
  EXPECT_LT(max_box, kSurfaceTol);
  RecordProperty("max_sphere_m", std::to_string(max_sphere));
  RecordProperty("max_box_m", std::to_string(max_box));
}

TEST(OrganizedCloudTest, OrganizedCloudMatchesDepthWithNanAndColour) {
  auto renderer = testing::MakeRenderer();
  ASSERT_NE(renderer, nullptr);
  Mesh box = procedural::MakeBox(0.2, 0.2, 0.2);
  box.colors.assign(box.vertices.size(), Eigen::Vector3f(0.9f, 0.1f, 0.4f));
  const MeshHandle h = renderer->Upload(box).value();
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0.05, 0, 1.0);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  const RenderedView view = renderer->Render(k, Pose::Identity(), {{h, T, 1}}).value();
  const pcl::PointCloud<pcl::PointXYZRGB> cloud = ToOrganizedCloud(view);
  ASSERT_EQ(cloud.width, 160u);
  ASSERT_EQ(cloud.height, 120u);
  ASSERT_TRUE(cloud.isOrganized());
  EXPECT_FALSE(cloud.is_dense);
  std::vector<int> pixels;
  const auto pts = UnprojectValid(view, &pixels);
  size_t finite = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      const pcl::PointXYZRGB& p = cloud.at(u, v);
      const float z = view.depth.at(u, v);
      if (z == 0) {
        EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z));
        continue;
      }
      const Eigen::Vector3f& q = pts[finite];
      ASSERT_EQ(pixels[finite], v * 160 + u);
      ++finite;
      EXPECT_EQ(p.getVector3fMap(), q);
      EXPECT_NEAR(p.x, (u - k.cx) * z / k.fx, 1e-6);
      EXPECT_NEAR(p.y, (v - k.cy) * z / k.fy, 1e-6);
      EXPECT_EQ(p.r, view.rgb.at(u, v, 0));
      EXPECT_EQ(p.g, view.rgb.at(u, v, 1));
      EXPECT_EQ(p.b, view.rgb.at(u, v, 2));
    }
  }
  EXPECT_EQ(finite, pts.size());
  EXPECT_GT(finite, 500u);
  pcl::PointCloud<pcl::PointXYZ> xyz;
  ToOrganizedCloud(view, &xyz);
  EXPECT_EQ(xyz.size(), cloud.size());
  EXPECT_EQ(xyz.at(80, 60).getVector3fMap(), cloud.at(80, 60).getVector3fMap());

  // A plane filling the image gives a dense cloud; a view without rgb gives black points.
  const MeshHandle plane = renderer->Upload(procedural::MakePlane(5, 5)).value();
  RenderOptions no_rgb;
  no_rgb.rgb = false;
  const RenderedView full = renderer->Render(k, Pose::Identity(), {{plane, T, 1}}, no_rgb).value();
  EXPECT_TRUE(full.rgb.empty());
  const auto dense = ToOrganizedCloud(full);
  EXPECT_TRUE(dense.is_dense);
  EXPECT_EQ(dense.at(3, 3).r, 0);
}


TEST(OrganizedCloudTest, FiniteCloudIsTheOrganizedCloudsReturnsInRowOrder) {
  auto renderer = testing::MakeRenderer();
  ASSERT_NE(renderer, nullptr);
  Mesh box = procedural::MakeBox(0.2, 0.1, 0.3);
  box.colors.assign(box.vertices.size(), Eigen::Vector3f(0.2f, 0.7f, 0.5f));
  const MeshHandle h = renderer->Upload(box).value();
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.03, 0.02, 0.9);
  const RenderedView view = renderer->Render(CameraIntrinsics::KinectV1(160, 120), Pose::Identity(), {{h, T, 1}}).value();
  const pcl::PointCloud<pcl::PointXYZRGB> organized = ToOrganizedCloud(view);
  pcl::PointCloud<pcl::PointXYZRGB> finite;
  finite.resize(7);  // stale content is replaced
  ToFiniteCloud(view, &finite);
  EXPECT_EQ(finite.height, 1u);
  EXPECT_EQ(finite.width, finite.size());
  EXPECT_TRUE(finite.is_dense);
  size_t next = 0;
  for (const pcl::PointXYZRGB& p : organized) {
    if (!std::isfinite(p.z)) continue;
    ASSERT_LT(next, finite.size());
    const pcl::PointXYZRGB& q = finite[next++];
    EXPECT_EQ(q.getVector3fMap(), p.getVector3fMap());  // bit for bit, not within a tolerance
    EXPECT_EQ(q.rgba, p.rgba);
  }
  EXPECT_EQ(next, finite.size());
  EXPECT_GT(finite.size(), 500u);
  EXPECT_LT(finite.size(), organized.size());
}

}  // namespace
}  // namespace perceptbench
