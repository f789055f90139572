// Peer test: our OSMesa renders of a real YCB mesh agree with PCL's own renderer
// (pcl::apps::RenderViewsTesselatedSphere, VTK) within one 5 mm voxel.
//
// Alignment: PCL returns each view in camera coordinates (x right, y down, z forward) with the pose
// object -> camera, but it rendered a copy of the model scaled to radius / 2 (largest side), so the
// camera really sat at 2 x largest side from the model's area-weighted centroid, not at `radius`
// (see tests/renderers/osmesa/pcl_render_util.h). We render from that true viewpoint with PCL's
// camera orientation and field of view and compare both clouds in the object frame. No ICP is
// needed: a frame or scale error would show up directly in the distances.
//
// Needs an X server for VTK: ctest runs it under `xvfb-run -a`; without a display it skips.
#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>

#include "datasets/core/data_root.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/views/unproject.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "tests/renderers/osmesa/mesh_test_util.h"
#include "tests/renderers/osmesa/pcl_render_util.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

constexpr const char* kMeshPath = "ycb/YcbMustardBottle/textured_simple_reoriented.obj";
constexpr double kVoxel = 0.005;     // metres, issue #3 "within one 5 mm voxel"
constexpr int kPclResolution = 150;  // PCL's default window size
constexpr float kPclRadius = 1.0f;   // PCL's default sphere radius
constexpr float kPclViewAngle = 57.0f;

CameraIntrinsics PclCamera(int resolution) {
  CameraIntrinsics k;
  k.width = k.height = resolution;
  k.fx = k.fy = (resolution / 2.0) / std::tan(kPclViewAngle / 2.0 * M_PI / 180.0);
  k.cx = k.cy = (resolution - 1) / 2.0;
  return k;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr ToCloud(const std::vector<Eigen::Vector3f>& pts, const Pose& T) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts) {
    const Eigen::Vector3f q = (T * p.cast<double>()).cast<float>();
    cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return cloud;
}

// Distances from every point of `from` to its nearest neighbour in `to`.
std::vector<float> NearestDistances(const pcl::PointCloud<pcl::PointXYZ>::Ptr& from,
                                    const pcl::PointCloud<pcl::PointXYZ>::Ptr& to) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(to);
  std::vector<float> out;
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  for (const auto& p : from->points) {
    if (tree.nearestKSearch(p, 1, idx, d2) == 1) out.push_back(std::sqrt(d2[0]));
  }
  return out;
}

double Quantile(std::vector<float> v, double q) {
  if (v.empty()) return std::nan("");
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + i, v.end());
  return v[i];
}

TEST(PclRendererPeerTest, YcbViewsAgreeWithPclRenderViewsTesselatedSphereWithinOneVoxel) {
#ifndef PB_HAVE_PCL_APPS
  GTEST_SKIP() << "built without PCL apps (pcl/apps/render_views_tesselated_sphere.h, libpcl_apps)";
#else
  const auto path = FindDataPath(kMeshPath);
  if (!path.ok()) GTEST_SKIP() << path.status().message();
  if (!testing::XDisplayAvailable()) GTEST_SKIP() << "no X display for PCL's VTK renderer: run under `xvfb-run -a`";
  const Mesh mesh = LoadMesh(*path).value();
  const Eigen::Vector3d centroid = testing::AreaWeightedCentroid(mesh);
  const double max_side = mesh.Bounds().sizes().maxCoeff();
  const double true_distance = 2.0 * max_side;  // = radius / PCL's scale factor (radius / 2 / max_side)

  const testing::PclViews pcl_views = testing::RenderWithPcl(mesh, kPclResolution, 1, false, kPclRadius, kPclViewAngle);
  ASSERT_EQ(pcl_views.clouds.size(), 80u);
  ASSERT_EQ(pcl_views.poses.size(), 80u);

  auto renderer = testing::MakeRenderer();
  ASSERT_NE(renderer, nullptr);
  const MeshHandle h = renderer->Upload(mesh).value();
  const CameraIntrinsics k_same = PclCamera(kPclResolution);   // PCL's sampling
  const CameraIntrinsics k_dense = PclCamera(3 * kPclResolution);  // dense reference surface

  std::vector<float> pcl_to_ours, ours_to_pcl, depth_diff;
  double count_ratio_min = 1e9, count_ratio_max = 0;
  for (size_t i = 0; i < pcl_views.clouds.size(); ++i) {
    const Pose T_cam_obj(pcl_views.poses[i].cast<double>());
    Pose T_obj_cam = T_cam_obj.inverse();
    T_obj_cam.translation() = centroid + (T_obj_cam.translation() - centroid) * (true_distance / kPclRadius);
    // PCL's cloud in the object frame.
    std::vector<Eigen::Vector3f> pcl_pts;
    for (const auto& p : pcl_views.clouds[i]->points) {
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) pcl_pts.push_back(p.getVector3fMap());
    }
    ASSERT_GT(pcl_pts.size(), 100u) << "view " << i;
    const auto pcl_obj = ToCloud(pcl_pts, T_cam_obj.inverse());
    // Ours, from the true viewpoint.
    RenderOptions opt;
    opt.rgb = opt.mask = false;
    const RenderedView dense = renderer->Render(k_dense, T_obj_cam, {{h, Pose::Identity(), 1}}, opt).value();
    const RenderedView same = renderer->Render(k_same, T_obj_cam, {{h, Pose::Identity(), 1}}, opt).value();
    const auto ours_same_pts = UnprojectValid(same);
    const auto ours_dense = ToCloud(UnprojectValid(dense), T_obj_cam);
    const auto ours_same = ToCloud(ours_same_pts, T_obj_cam);
    const double ratio = double(ours_same_pts.size()) / pcl_pts.size();
    count_ratio_min = std::min(count_ratio_min, ratio);
    count_ratio_max = std::max(count_ratio_max, ratio);
    for (float d : NearestDistances(pcl_obj, ours_dense)) pcl_to_ours.push_back(d);
    for (float d : NearestDistances(ours_same, pcl_obj)) ours_to_pcl.push_back(d);
    // Per-pixel: project PCL's points into our (dense) camera and compare with our depth there.
    const Pose T_cam_obj_true = T_obj_cam.inverse();
    for (const auto& p : pcl_obj->points) {
      const Eigen::Vector3d q = T_cam_obj_true * Eigen::Vector3d(p.x, p.y, p.z);
      const Eigen::Vector2d uv = k_dense.Project(q);
      const int u = int(std::lround(uv.x())), v = int(std::lround(uv.y()));
      if (u < 0 || v < 0 || u >= k_dense.width || v >= k_dense.height) continue;
      const float z = dense.depth.at(u, v);
      depth_diff.push_back(z > 0 ? std::abs(float(q.z()) - z) : 1.0f);
    }
  }
  const double p50 = Quantile(pcl_to_ours, 0.5), p95 = Quantile(pcl_to_ours, 0.95);
  const double r50 = Quantile(ours_to_pcl, 0.5), r95 = Quantile(ours_to_pcl, 0.95);
  const double z50 = Quantile(depth_diff, 0.5), z90 = Quantile(depth_diff, 0.9);
  std::printf("[ measured ] PCL->ours NN distance: median %.2f mm, p95 %.2f mm (%zu points)\n", p50 * 1e3, p95 * 1e3,
              pcl_to_ours.size());
  std::printf("[ measured ] ours->PCL NN distance: median %.2f mm, p95 %.2f mm (%zu points)\n", r50 * 1e3, r95 * 1e3,
              ours_to_pcl.size());
  std::printf("[ measured ] per-pixel |z_pcl - z_ours| (ours at 3x resolution): median %.2f mm, p90 %.2f mm\n", z50 * 1e3, z90 * 1e3);
  std::printf("[ measured ] valid-pixel count ours / PCL per view: %.3f .. %.3f\n", count_ratio_min, count_ratio_max);
  // PCL's own error budget: a 24-bit z-buffer read back and re-picked per pixel, with VTK display
  // coordinates at pixel corners (a half-pixel offset, ~1.4 mm here); ours is exact to the mesh.
  EXPECT_LT(p95, kVoxel);
  EXPECT_LT(r95, kVoxel);
  EXPECT_LT(p50, kVoxel / 5);
  EXPECT_LT(r50, kVoxel / 2);
  EXPECT_LT(z50, kVoxel / 5);
  EXPECT_LT(z90, kVoxel);
  // Same viewpoint and field of view: the same pixels see the object.
  EXPECT_GT(count_ratio_min, 0.95);
  EXPECT_LT(count_ratio_max, 1.05);
#endif
}

}  // namespace
}  // namespace perceptbench
