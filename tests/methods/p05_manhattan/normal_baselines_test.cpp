// Fig. 3's comparison normals (methods/p05_manhattan/normal_baselines.h) on analytic depth: a tilted
// plane gives its normal inside, facing the camera, at every pixel with enough neighbours; holes stay
// holes; bad input is named.
#include "methods/p05_manhattan/normal_baselines.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::p05 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The plane n . p = -d seen by the camera at 80 x 60: n = (0, -sin 30, -cos 30) (tilted up 30
// degrees, facing the camera), 2 m along the optical axis; columns 30..39 have no return.
struct TiltedPlane {
  CameraIntrinsics k = CameraIntrinsics::KinectV1(80, 60);
  Eigen::Vector3f n = Eigen::Vector3f(0.0f, -float(std::sin(kPi / 6)), -float(std::cos(kPi / 6)));
  DepthImage depth = DepthImage(80, 60, 1, 0.0f);
  TiltedPlane() {
    const Eigen::Vector3f on_plane(0, 0, 2);
    for (int v = 0; v < 60; ++v) {
      for (int u = 0; u < 80; ++u) {
        if (u >= 30 && u < 40) continue;
        const Eigen::Vector3f ray = k.Unproject(u, v, 1.0).cast<float>();
        depth.at(u, v) = n.dot(on_plane) / n.dot(ray);  // z where the ray meets the plane
      }
    }
  }
};

void ExpectPlaneNormals(const Result<OrientedGrid>& grid, const TiltedPlane& plane, double max_deg, int min_normals) {
  ASSERT_TRUE(grid.ok()) << grid.status().message();
  int normals = 0;
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 80; ++u) {
      const size_t i = size_t(v) * 80 + u;
      EXPECT_EQ(grid->points[i].allFinite(), !(u >= 30 && u < 40)) << u << "," << v;
      if (!grid->normals[i].allFinite()) continue;
      ++normals;
      EXPECT_NEAR(grid->normals[i].norm(), 1.0f, 1e-4f);
      EXPECT_GT(grid->normals[i].dot(plane.n), std::cos(max_deg * kPi / 180)) << u << "," << v;
    }
  }
  EXPECT_GE(normals, min_normals);
}

TEST(P05NormalBaselines, KdTreeNormalsOfATiltedPlane) {
  const TiltedPlane plane;
  StageTimes times;
  // 10 cm: ~5 px at 2 m at this size, neighbours on every side but near the image's edge.
  ExpectPlaneNormals(EstimateKdTreeNormals(plane.depth, plane.k, 0.1, &times), plane, 0.1, 70 * 60);
  EXPECT_TRUE(times.Has("normals"));
}

TEST(P05NormalBaselines, FalsNormalsOfATiltedPlane) {
  const TiltedPlane plane;
  // FALS fits over the window: the plane is exact, so every normal it gives is the plane's. The two
  // columns each side of the hole (within the 5 px window's half-size) have none: 66 x 60 normals.
  const Result<OrientedGrid> grid = EstimateFalsNormals(plane.depth, plane.k, 5, nullptr);
  ExpectPlaneNormals(grid, plane, 0.5, 66 * 60);
  for (int v = 0; v < 60; ++v) {
    for (int u : {28, 29, 40, 41}) EXPECT_FALSE(grid->normals[size_t(v) * 80 + u].allFinite()) << u << "," << v;
  }
}

TEST(P05NormalBaselines, BadInputIsNamed) {
  const TiltedPlane plane;
  auto window = EstimateFalsNormals(plane.depth, plane.k, 4, nullptr);
  ASSERT_FALSE(window.ok());
  EXPECT_NE(window.status().message().find("window_px"), std::string::npos);
  auto radius = EstimateKdTreeNormals(plane.depth, plane.k, 0.0, nullptr);
  ASSERT_FALSE(radius.ok());
  EXPECT_NE(radius.status().message().find("radius_m"), std::string::npos);
  auto size = EstimateKdTreeNormals(plane.depth, CameraIntrinsics::KinectV1(160, 120), 0.1, nullptr);
  ASSERT_FALSE(size.ok());
  EXPECT_NE(size.status().message().find("intrinsics"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::p05
