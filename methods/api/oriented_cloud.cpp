// The PCL filter / normal-estimation translation unit shared by the PCL-based methods (VoxelGrid and
// NormalEstimation through PCL's precompiled instantiations; no impl/*.hpp included).
#include "methods/api/oriented_cloud.h"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <exception>

#include "datasets/core/check.h"
#include "methods/api/serial_kdtree.h"
#include "methods/api/input_check.h"

namespace perceptbench {
namespace {

Status TooFew(const std::string& context, const char* stage, size_t have, int need) {
  return InvalidInput(context + ": empty_input: " + std::to_string(have) + " points after " + stage + ", need >= " +
                      std::to_string(need));
}

Result<pcl::PointCloud<pcl::PointNormal>::Ptr> MakeUnchecked(const Sample& sample, const std::string& method,
                                                             const OrientedCloudOptions& options, StageTimes* times) {
  const std::string context = method + ": sample \"" + sample.id + "\"";
  const size_t min_points = static_cast<size_t>(options.min_points);

  // ---- boundary: finite points only, is_dense recomputed ----
  auto xyz = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  {
    ScopedStageTimer timer(times, "sanitize");
    PB_ASSIGN_OR_RETURN(const auto finite, FiniteCloudCopy(sample, method, min_points));
    xyz->resize(finite->size());
    for (size_t i = 0; i < finite->size(); ++i) (*xyz)[i].getVector3fMap() = (*finite)[i].getVector3fMap();
    xyz->width = static_cast<uint32_t>(xyz->size());
    xyz->height = 1;
    xyz->is_dense = true;
  }

  // ---- voxel grid (centroid of each occupied voxel; deterministic order) ----
  auto down = xyz;
  if (options.voxel_leaf_m > 0.0) {
    ScopedStageTimer timer(times, "downsample");
    down = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const float leaf = static_cast<float>(options.voxel_leaf_m);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(xyz);
    grid.filter(*down);
    if (down->size() < min_points) return TooFew(context, "voxel downsampling", down->size(), options.min_points);
  }

  // ---- normals (radius search, flipped towards the sensor origin) ----
  ScopedStageTimer timer(times, "normals");
  pcl::PointCloud<pcl::Normal> normals;
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(down);
  // The same FLANN index and neighbours (sorted, as pcl::search::KdTree's default) without PCL's
  // per-query OpenMP region (serial_kdtree.h).
  estimation.setSearchMethod(std::make_shared<SerialKdTree<pcl::PointXYZ>>(/*sorted=*/true));
  estimation.setRadiusSearch(options.normal_radius_m);
  estimation.setViewPoint(0.0f, 0.0f, 0.0f);  // the sensor origin: the cloud is in the sensor frame
  estimation.compute(normals);
  if (normals.size() != down->size()) {
    return InternalError(context + ": NormalEstimation returned " + std::to_string(normals.size()) + " normals for " +
                         std::to_string(down->size()) + " points");
  }
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  out->reserve(down->size());
  for (size_t i = 0; i < down->size(); ++i) {
    const pcl::Normal& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) continue;
    pcl::PointNormal p;
    p.getVector3fMap() = (*down)[i].getVector3fMap();
    p.getNormalVector3fMap() = n.getNormalVector3fMap();
    p.curvature = n.curvature;
    out->push_back(p);
  }
  out->is_dense = true;
  if (out->size() < min_points) return TooFew(context, "dropping undefined normals", out->size(), options.min_points);
  return out;
}

}  // namespace

Result<pcl::PointCloud<pcl::PointNormal>::Ptr> MakeOrientedCloud(const Sample& sample, const std::string& method,
                                                                  const OrientedCloudOptions& options,
                                                                  StageTimes* times) {
  PB_CHECK(options.min_points >= 3 && options.voxel_leaf_m >= 0.0 && options.normal_radius_m > options.voxel_leaf_m)
      << "invalid OrientedCloudOptions";
  try {
    return MakeUnchecked(sample, method, options, times);
  } catch (const std::exception& e) {  // PCL reports some failures by throwing (pcl::PCLException)
    return InternalError(method + ": sample \"" + sample.id + "\": PCL threw: " + e.what());
  }
}

}  // namespace perceptbench
