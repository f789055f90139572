#include "methods/baselines/greedy_projection/greedy_projection.h"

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
Sample PlaneSample(double step = 0.002) {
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

TEST(GreedyProjectionTest, TriangulatesAPlanePatchWithNormalsTowardsTheSensor) {
  Result<std::unique_ptr<SurfaceReconstructor>> m = GreedyProjectionReconstructor::Create(json::object());
  ASSERT_TRUE(m.ok()) << m.status().message();
  const ReconstructionResult r = m.value()->Reconstruct(PlaneSample());
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  // 5 mm voxels over the 10 cm x ~9.6 cm patch: about 20 x 20 points, so up to ~2 * 19 * 19 triangles.
  EXPECT_GT(r.mesh.vertices.size(), 300u);
  EXPECT_GT(r.mesh.triangles.size(), r.mesh.vertices.size());  // a filled sheet, not a fringe
  EXPECT_TRUE(r.mesh.Validate().ok()) << r.mesh.Validate().message();
  ASSERT_EQ(r.mesh.normals.size(), r.mesh.vertices.size());
  const Eigen::Vector3f plane_normal(-std::sin(0.3f), 0.0f, std::cos(0.3f));
  for (size_t i = 0; i < r.mesh.vertices.size(); ++i) {
    EXPECT_LT(r.mesh.normals[i].dot(r.mesh.vertices[i]), 0.0f) << "normal " << i << " faces away from the sensor";
    EXPECT_GT(std::abs(r.mesh.normals[i].dot(plane_normal)), 0.99f) << i;
  }
  EXPECT_TRUE(r.edges.empty());
  EXPECT_TRUE(r.vertex_values.empty());
  for (const char* stage : {"sanitize", "downsample", "normals", "triangulation"}) {
    EXPECT_TRUE(r.times.Has(stage)) << stage;
  }
}

TEST(GreedyProjectionTest, PointsFartherApartThanTheSearchRadiusGiveAFailedStatus) {
  // 2 cm spacing: normals exist with a 5 cm radius, but no edge fits under 1 cm.
  const json p = {{"voxel_leaf_m", 0.0}, {"normal_radius_m", 0.05}, {"search_radius_m", 0.01}};
  Result<std::unique_ptr<SurfaceReconstructor>> m = GreedyProjectionReconstructor::Create(p);
  ASSERT_TRUE(m.ok()) << m.status().message();
  const ReconstructionResult r = m.value()->Reconstruct(PlaneSample(0.02));
  ASSERT_FALSE(r.status.ok());
  EXPECT_NE(r.status.message().find("produced no triangle"), std::string::npos) << r.status.message();
  EXPECT_TRUE(r.mesh.vertices.empty());
}

TEST(GreedyProjectionTest, ValidateNamesTheBadField) {
  struct Case {
    json j;
    std::string prefix;
  };
  const std::vector<Case> cases = {
      {{{"search_radius_m", 0.0}}, "search_radius_m: must be in"},
      {{{"mu", -1.0}}, "mu: must be > 0"},
      {{{"max_nearest_neighbors", 2}}, "max_nearest_neighbors: must be in [3, 10000]"},
      {{{"min_angle_deg", 70.0}}, "min_angle_deg: must be in [0, 60]"},
      {{{"max_angle_deg", 30.0}}, "max_angle_deg: must be in [60, 180]"},
      {{{"max_surface_angle_deg", 200.0}}, "max_surface_angle_deg: must be in [0, 180]"},
      {{{"normal_radius_m", 0.004}}, "normal_radius_m: must be > voxel_leaf_m"},
      {{{"normal_consistency", "yes"}}, "normal_consistency: expected true or false"},
  };
  for (const Case& c : cases) {
    Result<std::unique_ptr<SurfaceReconstructor>> r = GreedyProjectionReconstructor::Create(c.j);
    ASSERT_FALSE(r.ok()) << c.j.dump();
    EXPECT_EQ(r.status().message().rfind(c.prefix, 0), 0u) << c.j.dump() << " -> " << r.status().message();
  }
}

}  // namespace
}  // namespace perceptbench
