#include "methods/baselines/poisson/poisson.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

namespace perceptbench {
namespace {

using nlohmann::json;

/// A 10 cm square facing the camera at 0.8 m, tilted 0.3 rad about y, sampled every `step` metres.
Sample PoissonPlaneSample(double step = 0.002) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (double x = -0.05; x <= 0.05 + 1e-9; x += step) {
    for (double y = -0.05; y <= 0.05 + 1e-9; y += step) {
      pcl::PointXYZRGB p;
      p.x = float(x * std::cos(0.3));
      p.y = float(y);
      p.z = float(0.8 + x * std::sin(0.3));
      cloud.push_back(p);
    }
  }
  Sample s;
  s.id = "plane";
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(std::move(cloud));
  return s;
}

double PoissonPlaneDistance(const Eigen::Vector3f& v) {
  const Eigen::Vector3f n(-std::sin(0.3f), 0.0f, std::cos(0.3f));
  return std::abs(n.dot(v - Eigen::Vector3f(0, 0, 0.8f)));
}

TEST(PoissonTest, TrimmedSurfaceLiesOnThePlanePatch) {
  Result<std::unique_ptr<SurfaceReconstructor>> m = PoissonReconstructor::Create(json::object());
  ASSERT_TRUE(m.ok()) << m.status().message();
  const ReconstructionResult r = m.value()->Reconstruct(PoissonPlaneSample());
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_TRUE(r.mesh.Validate().ok()) << r.mesh.Validate().message();
  EXPECT_GT(r.mesh.triangles.size(), 100u);
  double mean = 0;
  for (const auto& v : r.mesh.vertices) {
    mean += PoissonPlaneDistance(v);
    // Trimmed to 5 mm of the samples: nothing beyond the patch's rim.
    EXPECT_LT(std::abs(v.y()), 0.05f + 0.007f);
  }
  EXPECT_LT(mean / r.mesh.vertices.size(), 0.002);
  for (const char* stage : {"sanitize", "downsample", "normals", "poisson", "trim"}) EXPECT_TRUE(r.times.Has(stage)) << stage;
}

/// Points on the front half of a 4 cm sphere at 0.8 m (the half a camera at the origin sees).
Sample PoissonHemisphereSample() {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 120; ++j) {
      const double theta = M_PI * 0.5 * (i + 0.5) / 60, phi = 2 * M_PI * j / 120;
      pcl::PointXYZRGB p;
      p.getVector3fMap() = Eigen::Vector3f(0, 0, 0.8f) + 0.04f * Eigen::Vector3f(float(std::sin(theta) * std::cos(phi)),
                                                                               float(std::sin(theta) * std::sin(phi)),
                                                                               float(-std::cos(theta)));
      cloud.push_back(p);
    }
  }
  Sample s;
  s.id = "hemisphere";
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(std::move(cloud));
  return s;
}

TEST(PoissonTest, TrimmingRemovesTheInventedBackOfAPartialView) {
  auto trimmed = PoissonReconstructor::Create(json::object()).value()->Reconstruct(PoissonHemisphereSample());
  auto closed = PoissonReconstructor::Create(json{{"trim_distance_m", 0.0}}).value()->Reconstruct(PoissonHemisphereSample());
  ASSERT_TRUE(trimmed.status.ok() && closed.status.ok()) << closed.status.message();
  EXPECT_GT(closed.mesh.triangles.size(), trimmed.mesh.triangles.size());
  float back_closed = 0, back_trimmed = 0;  // deepest z behind the sphere's equator (z = 0.8)
  for (const auto& v : closed.mesh.vertices) back_closed = std::max(back_closed, v.z() - 0.8f);
  for (const auto& v : trimmed.mesh.vertices) back_trimmed = std::max(back_trimmed, v.z() - 0.8f);
  EXPECT_GT(back_closed, 0.015f) << "Poisson closes the hemisphere behind the equator";
  EXPECT_LT(back_trimmed, 0.0075f) << "trimmed to 5 mm of the samples";
}

TEST(PoissonTest, ValidateNamesTheBadField) {
  for (const auto& [j, prefix] : std::vector<std::pair<json, std::string>>{
           {{{"depth", 1}}, "depth: must be in [2, 12]"},
           {{{"min_depth", 9}}, "min_depth: must be in [1, 8]"},
           {{{"scale", 0.5}}, "scale: must be in [1, 10]"},
           {{{"trim_distance_m", -1.0}}, "trim_distance_m: must be in"},
           {{{"normal_radius_m", 0.004}}, "normal_radius_m: must be > voxel_leaf_m"}}) {
    auto r = PoissonReconstructor::Create(j);
    ASSERT_FALSE(r.ok()) << j.dump();
    EXPECT_EQ(r.status().message().rfind(prefix, 0), 0u) << r.status().message();
  }
}

}  // namespace
}  // namespace perceptbench
