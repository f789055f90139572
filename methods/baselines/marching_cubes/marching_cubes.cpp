// The MarchingCubesHoppe translation unit (PCL's precompiled instantiation for PointNormal).
#include "methods/baselines/marching_cubes/marching_cubes.h"

#include <pcl/common/common.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/marching_cubes_hoppe.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>
#include <vector>

#include "datasets/core/check.h"
#include "methods/api/oriented_cloud.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status MarchingCubesParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_leaf_m", voxel_leaf_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("normal_radius_m", normal_radius_m, 0.0, 1.0));
  if (!(normal_radius_m > voxel_leaf_m)) {
    return params::FieldError("normal_radius_m", "must be > voxel_leaf_m (" + params::FormatNumber(voxel_leaf_m) +
                                                     "), got " + params::FormatNumber(normal_radius_m));
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 3));
  PB_RETURN_IF_ERROR(params::RequireInRange("grid_cell_m", grid_cell_m, 1e-5, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_grid_resolution", max_grid_resolution, 4, 512));
  if (!(distance_ignore_m < 0) && !(distance_ignore_m > 0)) {
    return params::FieldError("distance_ignore_m", "must be > 0 (or negative for none), got 0");
  }
  PB_RETURN_IF_ERROR(params::RequireInRange("distance_ignore_m", distance_ignore_m, -1.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("percentage_extend_grid", percentage_extend_grid, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("iso_level", iso_level, -1.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("trim_distance_m", trim_distance_m, 0.0, 10.0));
  return Status::Ok();
}

Result<std::unique_ptr<SurfaceReconstructor>> MarchingCubesReconstructor::Create(const nlohmann::json& j) {
  return params::CreateMethod<SurfaceReconstructor, MarchingCubesReconstructor, MarchingCubesParams>(j);
}

MarchingCubesReconstructor::MarchingCubesReconstructor(const MarchingCubesParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json MarchingCubesReconstructor::ParamsJson() const { return params::ToJson(params_); }

ReconstructionResult MarchingCubesReconstructor::Reconstruct(const Sample& sample) const {
  ReconstructionResult result;
  const std::string context = std::string(kName) + ": sample \"" + sample.id + "\"";
  Result<pcl::PointCloud<pcl::PointNormal>::Ptr> cloud =
      MakeOrientedCloud(sample, kName, OrientedCloudOptionsFrom(params_), &result.times);
  if (!cloud.ok()) {
    result.status = cloud.status();
    return result;
  }
  pcl::PointCloud<pcl::PointNormal> surface;
  std::vector<pcl::Vertices> polygons;
  try {
    ScopedStageTimer timer(&result.times, "marching_cubes");
    pcl::PointNormal lo, hi;
    pcl::getMinMax3D(*cloud.value(), lo, hi);
    const Eigen::Vector3f extent = (hi.getVector3fMap() - lo.getVector3fMap()) * float(1.0 + 2.0 * params_.percentage_extend_grid);
    int res[3];
    for (int k = 0; k < 3; ++k) {
      res[k] = std::clamp(int(std::ceil(extent[k] / params_.grid_cell_m)), 2, params_.max_grid_resolution);
    }
    pcl::MarchingCubesHoppe<pcl::PointNormal> mc;
    mc.setGridResolution(res[0], res[1], res[2]);
    mc.setPercentageExtendGrid(float(params_.percentage_extend_grid));
    mc.setIsoLevel(float(params_.iso_level));
    mc.setDistanceIgnore(float(params_.distance_ignore_m));
    mc.setInputCloud(cloud.value());
    mc.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    mc.reconstruct(surface, polygons);
  } catch (const std::exception& e) {
    result.status = InternalError(context + ": PCL threw: " + e.what());
    return result;
  }
  // Merge the per-triangle vertices PCL emits (coincident up to 1e-7 m) and drop collapsed triangles.
  Mesh& mesh = result.mesh;
  std::map<std::tuple<long long, long long, long long>, int> ids;
  auto vertex_id = [&](const Eigen::Vector3f& p) {
    const auto key = std::make_tuple(std::llround(p.x() * 1e7), std::llround(p.y() * 1e7), std::llround(p.z() * 1e7));
    auto [it, inserted] = ids.emplace(key, int(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(p);
    return it->second;
  };
  ScopedStageTimer trim_timer(&result.times, "trim");
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(cloud.value());
  std::vector<int> nearest(1);
  std::vector<float> d2(1);
  const double trim2 = params_.trim_distance_m * params_.trim_distance_m;
  for (const pcl::Vertices& poly : polygons) {
    if (poly.vertices.size() != 3) continue;
    bool ok = true;
    for (const auto v : poly.vertices) ok = ok && static_cast<size_t>(v) < surface.size() && surface[v].getVector3fMap().allFinite();
    if (!ok) continue;
    if (params_.trim_distance_m > 0) {
      pcl::PointNormal q;
      q.getVector3fMap() = (surface[poly.vertices[0]].getVector3fMap() + surface[poly.vertices[1]].getVector3fMap() +
                            surface[poly.vertices[2]].getVector3fMap()) / 3.0f;
      if (tree.nearestKSearch(q, 1, nearest, d2) < 1 || d2[0] > trim2) continue;
    }
    const Eigen::Vector3i t(vertex_id(surface[poly.vertices[0]].getVector3fMap()),
                            vertex_id(surface[poly.vertices[1]].getVector3fMap()),
                            vertex_id(surface[poly.vertices[2]].getVector3fMap()));
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    mesh.triangles.push_back(t);
  }
  if (mesh.triangles.empty()) {
    result.mesh = Mesh();
    result.status = InvalidInput(context + ": marching cubes produced no triangle from " +
                                 std::to_string(cloud.value()->size()) + " points (grid_cell_m " +
                                 params::FormatNumber(params_.grid_cell_m) + ")");
  }
  return result;
}

}  // namespace perceptbench
