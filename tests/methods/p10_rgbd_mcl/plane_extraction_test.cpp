#include "methods/p10_rgbd_mcl/plane_extraction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "tests/methods/conformance/sequence_conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench::p10 {
namespace {

// An empty 6 x 4 x 2.5 m box room seen from (1.2, 2.0) at 1 m, the conformance mount (15 degrees
// down), ray cast at 640 x 480.
struct ExtractionRoom {
  testing::BoxRoom world{Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 2.5)), {}};
  CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  Pose T_world_camera = testing::BasePose(Eigen::Vector3d(1.2, 2.0, 0.0)) * testing::BaseToCamera();
};

// The face (0..5: x = 0, x = max, y = 0, y = max, z = 0, z = max) a room point lies on, -1 if none.
int FaceOf(const Eigen::AlignedBox3d& room, const Eigen::Vector3d& p) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(p[axis] - room.min()[axis]) < 1e-6) return 2 * axis;
    if (std::abs(p[axis] - room.max()[axis]) < 1e-6) return 2 * axis + 1;
  }
  return -1;
}

// Per face, the area the camera sees of it within the 5 m depth cut: the pixels' footprints,
// z^2 cos(alpha) / (fx fy cos(theta)) (alpha: ray to optical axis, theta: ray to the face normal).
std::vector<double> VisibleFaceAreas(const ExtractionRoom& r, const DepthImage& depth) {
  std::vector<double> area(6, 0.0);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const double z = depth.at(u, v);
      if (!(z > 0) || z > 5.0) continue;
      const Eigen::Vector3d ray = r.k.Unproject(u, v, 1.0);
      const int face = FaceOf(r.world.room, r.T_world_camera * (z * ray));
      if (face < 0) continue;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[face / 2] = 1.0;
      const double cos_theta = std::abs(n.dot(r.T_world_camera.linear() * ray.normalized()));
      area[face] += z * z / ray.norm() / (r.k.fx * r.k.fy * cos_theta);
    }
  }
  return area;
}

TEST(P10PlaneExtraction, FindsTheFacesOfABoxRoom) {
  const ExtractionRoom r;
  const DepthImage depth = testing::RoomDepth(r.world, r.k, r.T_world_camera);
  const std::vector<double> truth = VisibleFaceAreas(r, depth);
  Result<PlaneExtraction> got = ExtractPlanes(depth, RgbImage(), r.k, PlaneExtractionParams());
  ASSERT_TRUE(got.ok()) << got.status().message();
  EXPECT_LE(got.value().iterations, 10);
  int matched = 0;
  for (int face = 0; face < 6; ++face) {
    if (truth[face] < 2.0) continue;  // only faces well above Algorithm 1's 1 m^2
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[face / 2] = 1.0;
    const double offset = face % 2 == 0 ? r.world.room.min()[face / 2] : r.world.room.max()[face / 2];
    bool found = false;
    for (const PlanarPolygon& cam : got.value().planes) {
      const PlanarPolygon w = TransformPolygon(cam, r.T_world_camera);
      const double angle_deg = std::acos(std::min(1.0, std::abs(w.normal.dot(n)))) * 180.0 / test_support::kPi;
      if (angle_deg > 1.0 || std::abs(w.normal.dot(w.centroid) - offset * (w.normal.dot(n) > 0 ? 1 : -1)) > 0.05) {
        continue;
      }
      found = true;
      EXPECT_NEAR(w.area_m2, truth[face], 0.1 * truth[face]) << "face " << face;
    }
    EXPECT_TRUE(found) << "face " << face << " (" << truth[face] << " m^2 visible)";
    matched += found ? 1 : 0;
  }
  EXPECT_GE(matched, 3) << "the far wall, the floor and a side wall at least";
  EXPECT_LE(got.value().planes.size(), 8u) << "the paper's 3-8 planes a frame";
}

// Every number of every plane, bit for bit.
bool SamePlanes(const PlaneExtraction& a, const PlaneExtraction& b) {
  if (a.planes.size() != b.planes.size() || a.iterations != b.iterations || a.voxels != b.voxels) return false;
  auto same = [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) { return std::memcmp(&x, &y, sizeof(x)) == 0; };
  for (size_t i = 0; i < a.planes.size(); ++i) {
    const PlanarPolygon &p = a.planes[i], &q = b.planes[i];
    if (!same(p.normal, q.normal) || !same(p.centroid, q.centroid) || p.hull.size() != q.hull.size() ||
        std::memcmp(&p.offset, &q.offset, sizeof(double)) != 0 ||
        std::memcmp(&p.area_m2, &q.area_m2, sizeof(double)) != 0 || p.point_count != q.point_count) {
      return false;
    }
    for (size_t k = 0; k < p.hull.size(); ++k) {
      if (!same(p.hull[k], q.hull[k])) return false;
    }
  }
  return true;
}

// The per-thread buffers ExtractPlanes reuses carry nothing from one frame to the next: a frame gives
// the same planes first, after another frame, and on another thread.
TEST(P10PlaneExtraction, RepeatedAndThreadedCallsGiveTheSamePlanes) {
  const ExtractionRoom r;
  DepthImage a = testing::RoomDepth(r.world, r.k, r.T_world_camera);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.01f);  // 1 cm, so the hulls see ragged edges
  for (float& z : a.data) z = z > 0 ? z + noise(rng) : z;
  const Pose other = testing::BasePose(Eigen::Vector3d(4.0, 1.5, 2.0)) * testing::BaseToCamera();
  const DepthImage b = testing::RoomDepth(r.world, r.k, other);
  const PlaneExtractionParams p;
  const PlaneExtraction first = ExtractPlanes(a, RgbImage(), r.k, p).value();
  ASSERT_GE(first.planes.size(), 3u);
  const PlaneExtraction between = ExtractPlanes(b, RgbImage(), r.k, p).value();
  EXPECT_FALSE(SamePlanes(first, between)) << "another view, other planes";
  const PlaneExtraction again = ExtractPlanes(a, RgbImage(), r.k, p).value();
  PlaneExtraction threaded;
  std::thread t([&] { threaded = ExtractPlanes(a, RgbImage(), r.k, p).value(); });
  t.join();
  EXPECT_TRUE(SamePlanes(first, again));
  EXPECT_TRUE(SamePlanes(first, threaded));
}

TEST(P10PlaneExtraction, BadInputIsAnError) {
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(64, 48);
  EXPECT_FALSE(ExtractPlanes(DepthImage(32, 24, 1, 1.0f), RgbImage(), k, PlaneExtractionParams()).ok());
  PlaneExtractionParams bad;
  bad.voxel_m = 0.0;
  EXPECT_FALSE(ExtractPlanes(DepthImage(64, 48, 1, 1.0f), RgbImage(), k, bad).ok());
  Result<PlaneExtraction> empty = ExtractPlanes(DepthImage(64, 48, 1, 0.0f), RgbImage(), k, PlaneExtractionParams());
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty.value().planes.empty());
}

}  // namespace
}  // namespace perceptbench::p10
