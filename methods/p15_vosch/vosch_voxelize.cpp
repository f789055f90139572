// The PCL part of p15's descriptors: normals (pcl::NormalEstimation), r_min / r_max at the voxel
// centroids (pcl::RSDEstimation, PCL's precompiled instantiation <PointXYZRGB, Normal,
// PrincipalRadiiRSD>), the integer voxel grid and its surface types.
#include <pcl/features/normal_3d.h>
#include <pcl/features/rsd.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <unordered_map>

#include "datasets/core/check.h"
#include "methods/api/input_check.h"
#include "methods/p15_vosch/vosch_descriptor.h"

namespace perceptbench::p15 {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

int64_t PackKey(int x, int y, int z) {
  // 21 bits per axis (+-1e6 voxels: +-10 km at 1 cm).
  constexpr int64_t kOffset = 1 << 20;
  return ((int64_t(x) + kOffset) << 42) | ((int64_t(y) + kOffset) << 21) | (int64_t(z) + kOffset);
}

Result<VoxelizedView> VoxelizeUnchecked(const Sample& sample, const VoschFeatureParams& params,
                                        const std::string& method) {
  const std::string context = method + ": sample \"" + sample.id + "\"";
  PB_ASSIGN_OR_RETURN(const Cloud::Ptr cloud, FiniteCloudCopy(sample, method, size_t(params.min_points)));

  // ---- voxel grid (colour = mean RGB of every point, centroid) ----
  struct Accum {
    std::array<int, 3> index;
    double x = 0, y = 0, z = 0, r = 0, g = 0, b = 0;
    int n = 0;
  };
  std::vector<Accum> cells;
  std::unordered_map<int64_t, int> cell_of;
  cell_of.reserve(cloud->size() / 4 + 16);
  const double inv = 1.0 / params.voxel_m;
  for (const auto& p : cloud->points) {
    const int ix = static_cast<int>(std::floor(p.x * inv));
    const int iy = static_cast<int>(std::floor(p.y * inv));
    const int iz = static_cast<int>(std::floor(p.z * inv));
    if (std::abs(ix) >= (1 << 20) || std::abs(iy) >= (1 << 20) || std::abs(iz) >= (1 << 20)) {
      return InvalidInput(context + ": point (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                          std::to_string(p.z) + ") is too far from the origin for the voxel grid");
    }
    auto [it, inserted] = cell_of.emplace(PackKey(ix, iy, iz), static_cast<int>(cells.size()));
    if (inserted) cells.push_back(Accum{{ix, iy, iz}});
    Accum& a = cells[it->second];
    a.x += p.x;
    a.y += p.y;
    a.z += p.z;
    a.r += p.r;
    a.g += p.g;
    a.b += p.b;
    a.n += 1;
  }
  if (static_cast<int>(cells.size()) < params.min_voxels) {
    return InvalidInput(context + ": empty_input: " + std::to_string(cells.size()) + " occupied voxel(s) of " +
                        std::to_string(params.voxel_m) + " m, need min_voxels = " + std::to_string(params.min_voxels));
  }

  // ---- surface for normals and RSD ----
  Cloud::Ptr surface = cloud;
  if (params.surface_leaf_m > 0.0) {
    surface = pcl::make_shared<Cloud>();
    pcl::VoxelGrid<pcl::PointXYZRGB> grid;
    const float leaf = static_cast<float>(params.surface_leaf_m);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(cloud);
    grid.filter(*surface);
  }
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  {
    // Normals need no sorted neighbours (sorting hundreds of neighbours per point is a third of the
    // time at 2 cm); RSD below does (its reference normal is the nearest point's).
    auto unsorted = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>(/*sorted=*/false);
    unsorted->setInputCloud(surface);
    pcl::NormalEstimation<pcl::PointXYZRGB, pcl::Normal> ne;
    ne.setInputCloud(surface);
    ne.setSearchMethod(unsorted);
    ne.setRadiusSearch(params.normal_radius_m);
    ne.compute(*normals);
  }
  // Points without a normal (fewer than 3 neighbours) would put NaN into RSD's angles: drop them.
  pcl::Indices valid;
  valid.reserve(surface->size());
  for (size_t i = 0; i < normals->size(); ++i) {
    const auto& n = (*normals)[i];
    if (std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z)) {
      valid.push_back(static_cast<int>(i));
    }
  }
  if (valid.size() < 2) {
    return InvalidInput(context + ": empty_input: " + std::to_string(valid.size()) +
                        " point(s) with a defined normal (radius " + std::to_string(params.normal_radius_m) + " m)");
  }
  if (valid.size() != surface->size()) {
    auto kept = pcl::make_shared<Cloud>(*surface, valid);
    auto kept_normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>(*normals, valid);
    surface = kept;
    normals = kept_normals;
  }
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>(/*sorted=*/true);
  tree->setInputCloud(surface);

  // ---- r_min / r_max at the voxel centroids over the surface ----
  auto centroids = pcl::make_shared<Cloud>();
  centroids->resize(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    const Accum& a = cells[i];
    auto& c = (*centroids)[i];
    c.x = static_cast<float>(a.x / a.n);
    c.y = static_cast<float>(a.y / a.n);
    c.z = static_cast<float>(a.z / a.n);
  }
  pcl::PointCloud<pcl::PrincipalRadiiRSD> radii;
  {
    pcl::RSDEstimation<pcl::PointXYZRGB, pcl::Normal, pcl::PrincipalRadiiRSD> rsd;
    rsd.setInputCloud(centroids);
    rsd.setSearchSurface(surface);
    rsd.setInputNormals(normals);
    rsd.setSearchMethod(tree);
    rsd.setRadiusSearch(params.rsd_radius_m);
    rsd.setNrSubdivisions(params.rsd_subdivisions);
    rsd.setPlaneRadius(params.rsd_plane_radius_m);
    rsd.compute(radii);
  }
  if (radii.size() != cells.size()) {
    return InternalError(context + ": RSDEstimation returned " + std::to_string(radii.size()) + " radii for " +
                         std::to_string(cells.size()) + " voxels");
  }

  std::vector<Voxel> voxels(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    const Accum& a = cells[i];
    Voxel& v = voxels[i];
    v.index = a.index;
    v.num_points = a.n;
    v.rgb = {static_cast<float>(a.r / (255.0 * a.n)), static_cast<float>(a.g / (255.0 * a.n)),
             static_cast<float>(a.b / (255.0 * a.n))};
    const double r_min = radii[i].r_min, r_max = radii[i].r_max;
    // A centroid with fewer than 2 surface points within the radius gets r = 0 from PCL: noise.
    v.type = std::isfinite(r_min) && std::isfinite(r_max) ? ClassifySurface(r_min, r_max, params) : SurfaceType::kNoise;
  }
  return VoxelizedView::FromVoxels(params.voxel_m, std::move(voxels));
}

}  // namespace

Result<VoxelizedView> VoxelizeView(const Sample& sample, const VoschFeatureParams& params, const std::string& method,
                                   StageTimes* times) {
  PB_CHECK(params.Validate().ok()) << params.Validate().message();
  ScopedStageTimer timer(times, "descriptor");
  try {
    return VoxelizeUnchecked(sample, params, method);
  } catch (const std::exception& e) {  // PCL reports some failures by throwing (pcl::PCLException)
    return InternalError(method + ": sample \"" + sample.id + "\": PCL threw: " + e.what());
  }
}

Result<std::vector<float>> ComputeDescriptorFromSample(const Sample& sample, DescriptorKind kind,
                                                       const VoschFeatureParams& params,
                                                       const ColorThresholds& thresholds, StageTimes* times) {
  PB_ASSIGN_OR_RETURN(const VoxelizedView view, VoxelizeView(sample, params, "p15_" + DescriptorName(kind), times));
  ScopedStageTimer timer(times, "descriptor");
  return ComputeDescriptor(view, kind, thresholds);
}

}  // namespace perceptbench::p15
