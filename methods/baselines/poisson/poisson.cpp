// The Poisson translation unit (PCL's precompiled instantiation for PointNormal).
#include "methods/baselines/poisson/poisson.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/poisson.h>

#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "datasets/core/check.h"
#include "methods/api/oriented_cloud.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status PoissonParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_leaf_m", voxel_leaf_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("normal_radius_m", normal_radius_m, 0.0, 1.0));
  if (!(normal_radius_m > voxel_leaf_m)) {
    return params::FieldError("normal_radius_m", "must be > voxel_leaf_m (" + params::FormatNumber(voxel_leaf_m) +
                                                     "), got " + params::FormatNumber(normal_radius_m));
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 3));
  PB_RETURN_IF_ERROR(params::RequireInRange("depth", depth, 2, 12));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_depth", min_depth, 1, depth));
  PB_RETURN_IF_ERROR(params::RequireInRange("point_weight", point_weight, 0.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale", scale, 1.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("samples_per_node", samples_per_node, 0.1, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("degree", degree, 1, 5));
  PB_RETURN_IF_ERROR(params::RequireInRange("trim_distance_m", trim_distance_m, 0.0, 10.0));
  return Status::Ok();
}

Result<std::unique_ptr<SurfaceReconstructor>> PoissonReconstructor::Create(const nlohmann::json& j) {
  return params::CreateMethod<SurfaceReconstructor, PoissonReconstructor, PoissonParams>(j);
}

PoissonReconstructor::PoissonReconstructor(const PoissonParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json PoissonReconstructor::ParamsJson() const { return params::ToJson(params_); }

ReconstructionResult PoissonReconstructor::Reconstruct(const Sample& sample) const {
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
    ScopedStageTimer timer(&result.times, "poisson");
    // PCL's Poisson (Kazhdan's PoissonRecon code) keeps static state: two concurrent reconstructions
    // crash (found by the conformance suite's concurrency test). Serialise them.
    static std::mutex poisson_mutex;
    std::lock_guard<std::mutex> lock(poisson_mutex);
    pcl::Poisson<pcl::PointNormal> poisson;
    poisson.setDepth(params_.depth);
    poisson.setMinDepth(params_.min_depth);
    poisson.setPointWeight(float(params_.point_weight));
    poisson.setScale(float(params_.scale));
    poisson.setSamplesPerNode(float(params_.samples_per_node));
    poisson.setDegree(params_.degree);
    poisson.setInputCloud(cloud.value());
    poisson.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    poisson.reconstruct(surface, polygons);
  } catch (const std::exception& e) {
    result.status = InternalError(context + ": PCL threw: " + e.what());
    return result;
  }
  // Trim (see the header) and compact the vertices.
  std::vector<Eigen::Vector3i> kept;
  {
    ScopedStageTimer timer(&result.times, "trim");
    pcl::KdTreeFLANN<pcl::PointNormal> tree;
    tree.setInputCloud(cloud.value());
    std::vector<int> index(1);
    std::vector<float> d2(1);
    const double trim2 = params_.trim_distance_m * params_.trim_distance_m;
    for (const pcl::Vertices& poly : polygons) {
      if (poly.vertices.size() != 3) continue;
      bool in_range = true;
      for (const auto v : poly.vertices) in_range = in_range && static_cast<size_t>(v) < surface.size();
      if (!in_range) continue;
      const Eigen::Vector3f a = surface[poly.vertices[0]].getVector3fMap(), b = surface[poly.vertices[1]].getVector3fMap(),
                            c = surface[poly.vertices[2]].getVector3fMap();
      if (!a.allFinite() || !b.allFinite() || !c.allFinite()) continue;
      if (params_.trim_distance_m > 0) {
        pcl::PointNormal q;
        q.getVector3fMap() = (a + b + c) / 3.0f;
        if (tree.nearestKSearch(q, 1, index, d2) < 1 || d2[0] > trim2) continue;
      }
      kept.emplace_back(int(poly.vertices[0]), int(poly.vertices[1]), int(poly.vertices[2]));
    }
  }
  std::vector<int> remap(surface.size(), -1);
  Mesh& mesh = result.mesh;
  for (const Eigen::Vector3i& t : kept) {
    Eigen::Vector3i out;
    for (int k = 0; k < 3; ++k) {
      int& r = remap[t[k]];
      if (r < 0) {
        r = int(mesh.vertices.size());
        mesh.vertices.push_back(surface[t[k]].getVector3fMap());
      }
      out[k] = r;
    }
    mesh.triangles.push_back(out);
  }
  if (mesh.triangles.empty()) {
    result.mesh = Mesh();
    result.status = InvalidInput(context + ": Poisson left no triangle within trim_distance_m " +
                                 params::FormatNumber(params_.trim_distance_m) + " of the " +
                                 std::to_string(cloud.value()->size()) + " points");
  }
  return result;
}

}  // namespace perceptbench
