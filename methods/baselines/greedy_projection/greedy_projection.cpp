// The GreedyProjectionTriangulation translation unit (PCL's precompiled instantiation for
// PointNormal; no impl/*.hpp included).
#include "methods/baselines/greedy_projection/greedy_projection.h"

#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>

#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <vector>

#include "datasets/core/check.h"
#include "methods/api/oriented_cloud.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status GreedyProjectionParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_leaf_m", voxel_leaf_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("normal_radius_m", normal_radius_m, 0.0, 1.0));
  if (!(normal_radius_m > voxel_leaf_m)) {
    return params::FieldError("normal_radius_m", "must be > voxel_leaf_m (" + params::FormatNumber(voxel_leaf_m) +
                                                     "), got " + params::FormatNumber(normal_radius_m));
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 3));
  PB_RETURN_IF_ERROR(params::RequireInRange("search_radius_m", search_radius_m, 1e-6, 10.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("mu", mu, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_nearest_neighbors", max_nearest_neighbors, 3, 10000));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_surface_angle_deg", max_surface_angle_deg, 0.0, 180.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_angle_deg", min_angle_deg, 0.0, 60.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_angle_deg", max_angle_deg, 60.0, 180.0));
  return Status::Ok();
}

Result<std::unique_ptr<SurfaceReconstructor>> GreedyProjectionReconstructor::Create(const nlohmann::json& j) {
  return params::CreateMethod<SurfaceReconstructor, GreedyProjectionReconstructor, GreedyProjectionParams>(j);
}

GreedyProjectionReconstructor::GreedyProjectionReconstructor(const GreedyProjectionParams& params)
    : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json GreedyProjectionReconstructor::ParamsJson() const { return params::ToJson(params_); }

ReconstructionResult GreedyProjectionReconstructor::Reconstruct(const Sample& sample) const {
  ReconstructionResult result;
  const std::string context = std::string(kName) + ": sample \"" + sample.id + "\"";
  Result<pcl::PointCloud<pcl::PointNormal>::Ptr> cloud =
      MakeOrientedCloud(sample, kName, OrientedCloudOptionsFrom(params_), &result.times);
  if (!cloud.ok()) {
    result.status = cloud.status();
    return result;
  }
  const auto& points = *cloud.value();
  std::vector<pcl::Vertices> polygons;
  try {
    ScopedStageTimer timer(&result.times, "triangulation");
    constexpr double kDegToRad = M_PI / 180.0;
    pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
    gp3.setSearchRadius(params_.search_radius_m);
    gp3.setMu(params_.mu);
    gp3.setMaximumNearestNeighbors(params_.max_nearest_neighbors);
    gp3.setMaximumSurfaceAngle(params_.max_surface_angle_deg * kDegToRad);
    gp3.setMinimumAngle(params_.min_angle_deg * kDegToRad);
    gp3.setMaximumAngle(params_.max_angle_deg * kDegToRad);
    gp3.setNormalConsistency(params_.normal_consistency);
    gp3.setInputCloud(cloud.value());
    gp3.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    gp3.reconstruct(polygons);
  } catch (const std::exception& e) {
    result.status = InternalError(context + ": PCL threw: " + e.what());
    return result;
  }
  Mesh& mesh = result.mesh;
  mesh.vertices.reserve(points.size());
  mesh.normals.reserve(points.size());
  for (const auto& p : points) {
    mesh.vertices.push_back(p.getVector3fMap());
    mesh.normals.push_back(p.getNormalVector3fMap());
  }
  for (const pcl::Vertices& poly : polygons) {
    if (poly.vertices.size() != 3) continue;
    bool in_range = true;
    for (const auto v : poly.vertices) in_range = in_range && v >= 0 && static_cast<size_t>(v) < points.size();
    if (!in_range) continue;
    mesh.triangles.emplace_back(int(poly.vertices[0]), int(poly.vertices[1]), int(poly.vertices[2]));
  }
  if (mesh.triangles.empty()) {
    result.mesh = Mesh();
    result.status = InvalidInput(context + ": greedy projection produced no triangle from " +
                                 std::to_string(points.size()) + " points (search_radius_m " +
                                 params::FormatNumber(params_.search_radius_m) + ")");
  }
  return result;
}

}  // namespace perceptbench
