#include "methods/baselines/marching_cubes/marching_cubes.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

namespace perceptbench {
namespace {

using nlohmann::json;

/// Points on the front half of a 4 cm sphere at 0.8 m (the half a camera at the origin sees).
Sample HemisphereSample() {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  const Eigen::Vector3f c(0, 0, 0.8f);
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 120; ++j) {
      const double theta = M_PI * 0.5 * (i + 0.5) / 60;  // from the -z pole (facing the camera)
      const double phi = 2 * M_PI * j / 120;
      pcl::PointXYZRGB p;
      p.getVector3fMap() = c + 0.04f * Eigen::Vector3f(float(std::sin(theta) * std::cos(phi)),
                                                       float(std::sin(theta) * std::sin(phi)), float(-std::cos(theta)));
      cloud.push_back(p);
    }
  }
  Sample s;
  s.id = "hemisphere";
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(std::move(cloud));
  return s;
}

TEST(MarchingCubesTest, IsoSurfaceLiesOnTheSphereWithSharedVertices) {
  auto m = MarchingCubesReconstructor::Create(json::object());
  ASSERT_TRUE(m.ok()) << m.status().message();
  const ReconstructionResult r = m.value()->Reconstruct(HemisphereSample());
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_TRUE(r.mesh.Validate().ok()) << r.mesh.Validate().message();
  EXPECT_GT(r.mesh.triangles.size(), 100u);
  EXPECT_LT(r.mesh.vertices.size(), 2 * r.mesh.triangles.size()) << "vertices not merged";
  double mean = 0;
  for (const auto& v : r.mesh.vertices) mean += std::abs((v - Eigen::Vector3f(0, 0, 0.8f)).norm() - 0.04f);
  EXPECT_LT(mean / r.mesh.vertices.size(), 0.002);
  for (const char* stage : {"sanitize", "downsample", "normals", "marching_cubes", "trim"}) EXPECT_TRUE(r.times.Has(stage)) << stage;
}

TEST(MarchingCubesTest, ValidateNamesTheBadField) {
  for (const auto& [j, prefix] : std::vector<std::pair<json, std::string>>{
           {{{"grid_cell_m", 0.0}}, "grid_cell_m: must be in"},
           {{{"max_grid_resolution", 2}}, "max_grid_resolution: must be in [4, 512]"},
           {{{"distance_ignore_m", 0.0}}, "distance_ignore_m: must be > 0"},
           {{{"percentage_extend_grid", 2.0}}, "percentage_extend_grid: must be in [0, 1]"}}) {
    auto r = MarchingCubesReconstructor::Create(j);
    ASSERT_FALSE(r.ok()) << j.dump();
    EXPECT_EQ(r.status().message().rfind(prefix, 0), 0u) << r.status().message();
  }
}

}  // namespace
}  // namespace perceptbench
