// The PCL part of p15's descriptors: normals (pcl::NormalEstimation), r_min / r_max at the voxel
// centroids (pcl::RSDEstimation, PCL's precompiled instantiation <PointXYZRGB, Normal,
// PrincipalRadiiRSD>), the integer voxel grid and its surface types.
#include <pcl/features/normal_3d.h>
#include <pcl/features/rsd.h>
#include <pcl/features/impl/rsd.hpp>  // pcl::computeRSD for our own neighbour lists
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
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

Status TooFewNormals(size_t valid, const VoschFeatureParams& params, const std::string& context) {
  return InvalidInput(context + ": empty_input: " + std::to_string(valid) + " point(s) with a defined normal (radius " +
                      std::to_string(params.normal_radius_m) + " m)");
}

/// The reference path: pcl::NormalEstimation over a k-d tree of the surface, then pcl::RSDEstimation
/// at the voxel centroids over the points with a defined normal (a second, sorted k-d tree: RSD takes
/// its reference normal from the nearest neighbour).
Result<std::vector<pcl::PrincipalRadiiRSD>> RadiiByPclKdTree(Cloud::Ptr surface,
                                                            const std::vector<std::array<float, 3>>& centroid_xyz,
                                                            const VoschFeatureParams& params,
                                                            const std::string& context) {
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
  if (valid.size() < 2) return TooFewNormals(valid.size(), params, context);
  if (valid.size() != surface->size()) {
    auto kept = pcl::make_shared<Cloud>(*surface, valid);
    auto kept_normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>(*normals, valid);
    surface = kept;
    normals = kept_normals;
  }
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>(/*sorted=*/true);
  tree->setInputCloud(surface);
  auto centroids = pcl::make_shared<Cloud>();
  centroids->resize(centroid_xyz.size());
  for (size_t i = 0; i < centroid_xyz.size(); ++i) {
    auto& c = (*centroids)[i];
    c.x = centroid_xyz[i][0];
    c.y = centroid_xyz[i][1];
    c.z = centroid_xyz[i][2];
  }
  pcl::PointCloud<pcl::PrincipalRadiiRSD> radii;
  pcl::RSDEstimation<pcl::PointXYZRGB, pcl::Normal, pcl::PrincipalRadiiRSD> rsd;
  rsd.setInputCloud(centroids);
  rsd.setSearchSurface(surface);
  rsd.setInputNormals(normals);
  rsd.setSearchMethod(tree);
  rsd.setRadiusSearch(params.rsd_radius_m);
  rsd.setNrSubdivisions(params.rsd_subdivisions);
  rsd.setPlaneRadius(params.rsd_plane_radius_m);
  rsd.compute(radii);
  return std::vector<pcl::PrincipalRadiiRSD>(radii.begin(), radii.end());
}

/// The surface points bucketed in cubic cells (edge `cell_m`, cell (i, j, k) = [i, i+1) x [j, j+1) x
/// [k, k+1) cell_m in coordinates relative to `origin_`), with each cell's point count, sum and sum
/// of outer products (double, relative to origin_) for whole-cell accumulation. Dense lookup over the
/// bounding box of the cells (Make fails when that is too large, and the caller uses the k-d tree).
class CellGrid {
 public:
  static bool Make(const Cloud& surface, double cell_m, CellGrid* grid) {
    const size_t n = surface.size();
    if (n == 0) return false;
    grid->inv_ = 1.0 / cell_m;
    grid->cell_m_ = cell_m;
    std::array<int, 3> lo{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(),
                          std::numeric_limits<int>::max()};
    std::array<int, 3> hi{std::numeric_limits<int>::min(), std::numeric_limits<int>::min(),
                          std::numeric_limits<int>::min()};
    std::vector<std::array<int, 3>> idx(n);
    for (size_t i = 0; i < n; ++i) {
      const auto& p = surface[i];
      idx[i] = {static_cast<int>(std::floor(p.x * grid->inv_)), static_cast<int>(std::floor(p.y * grid->inv_)),
                static_cast<int>(std::floor(p.z * grid->inv_))};
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], idx[i][a]);
        hi[a] = std::max(hi[a], idx[i][a]);
      }
    }
    size_t cells = 1;
    for (int a = 0; a < 3; ++a) {
      grid->dims_[a] = hi[a] - lo[a] + 1;
      cells *= size_t(grid->dims_[a]);
      if (cells > kMaxCells) return false;
    }
    grid->lo_ = lo;
    for (int a = 0; a < 3; ++a) grid->origin_[a] = lo[a] * cell_m;
    // Counting sort of the points by cell.
    std::vector<int> cell_of(n);
    std::vector<int> count(cells + 1, 0);
    for (size_t i = 0; i < n; ++i) {
      cell_of[i] = grid->Linear(idx[i][0] - lo[0], idx[i][1] - lo[1], idx[i][2] - lo[2]);
      count[cell_of[i] + 1] += 1;
    }
    grid->lookup_.assign(cells, -1);
    grid->cells_.clear();
    std::vector<int> start(cells, 0);
    int running = 0;
    for (size_t c = 0; c < cells; ++c) {
      start[c] = running;
      if (count[c + 1] > 0) {
        grid->lookup_[c] = static_cast<int>(grid->cells_.size());
        Cell cell;
        cell.begin = running;
        cell.end = running + count[c + 1];
        const int z = static_cast<int>(c / (size_t(grid->dims_[0]) * grid->dims_[1]));
        const int y = static_cast<int>((c / grid->dims_[0]) % grid->dims_[1]);
        const int x = static_cast<int>(c % grid->dims_[0]);
        cell.box_lo = {x * cell_m, y * cell_m, z * cell_m};
        grid->cells_.push_back(cell);
      }
      running += count[c + 1];
    }
    grid->order_.resize(n);
    grid->xyz_.resize(n);
    std::vector<int> fill = start;
    for (size_t i = 0; i < n; ++i) {
      const int slot = fill[cell_of[i]]++;
      grid->order_[slot] = static_cast<int>(i);
      const auto& p = surface[i];
      grid->xyz_[slot] = {p.x - grid->origin_[0], p.y - grid->origin_[1], p.z - grid->origin_[2]};
    }
    for (Cell& cell : grid->cells_) {
      for (int k = cell.begin; k < cell.end; ++k) {
        const auto& q = grid->xyz_[k];
        for (int a = 0; a < 3; ++a) cell.sum[a] += q[a];
        cell.sum2[0] += q[0] * q[0];
        cell.sum2[1] += q[0] * q[1];
        cell.sum2[2] += q[0] * q[2];
        cell.sum2[3] += q[1] * q[1];
        cell.sum2[4] += q[1] * q[2];
        cell.sum2[5] += q[2] * q[2];
      }
    }
    return true;
  }

  /// Position (relative to the origin) of the surface point i.
  std::array<double, 3> Relative(const pcl::PointXYZRGB& p) const {
    return {p.x - origin_[0], p.y - origin_[1], p.z - origin_[2]};
  }

  /// Count, sum and sum of outer products of the points within `radius` of q (relative coordinates).
  void BallMoments(const std::array<double, 3>& q, double radius, double* n, double sum[3], double sum2[6]) const {
    const double r2 = radius * radius;
    *n = 0;
    std::fill(sum, sum + 3, 0.0);
    std::fill(sum2, sum2 + 6, 0.0);
    ForCells(q, radius, [&](const Cell& cell) {
      double dmin2 = 0.0, dmax2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double l = cell.box_lo[a], h = l + cell_m_;
        const double below = l - q[a], above = q[a] - h;
        const double out = std::max({below, above, 0.0});
        dmin2 += out * out;
        const double far = std::max(q[a] - l, h - q[a]);
        dmax2 += far * far;
      }
      if (dmin2 > r2) return;
      if (dmax2 <= r2) {
        *n += cell.end - cell.begin;
        for (int a = 0; a < 3; ++a) sum[a] += cell.sum[a];
        for (int a = 0; a < 6; ++a) sum2[a] += cell.sum2[a];
        return;
      }
      for (int k = cell.begin; k < cell.end; ++k) {
        const auto& p = xyz_[k];
        const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        if (dx * dx + dy * dy + dz * dz > r2) continue;
        *n += 1;
        sum[0] += p[0];
        sum[1] += p[1];
        sum[2] += p[2];
        sum2[0] += p[0] * p[0];
        sum2[1] += p[0] * p[1];
        sum2[2] += p[0] * p[2];
        sum2[3] += p[1] * p[1];
        sum2[4] += p[1] * p[2];
        sum2[5] += p[2] * p[2];
      }
    });
  }

  /// Calls f(original point index, squared distance) for every point within `radius` of q.
  template <class F>
  void ForPointsWithin(const std::array<double, 3>& q, double radius, F&& f) const {
    const double r2 = radius * radius;
    ForCells(q, radius, [&](const Cell& cell) {
      for (int k = cell.begin; k < cell.end; ++k) {
        const auto& p = xyz_[k];
        const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 <= r2) f(order_[k], d2);
      }
    });
  }

 private:
  static constexpr size_t kMaxCells = size_t(1) << 24;  // 64 MiB of lookup
  struct Cell {
    int begin = 0, end = 0;
    std::array<double, 3> box_lo{};
    std::array<double, 3> sum{};
    std::array<double, 6> sum2{};  // xx xy xz yy yz zz
  };
  int Linear(int x, int y, int z) const { return (z * dims_[1] + y) * dims_[0] + x; }

  /// f(cell) for every occupied cell overlapping the axis-aligned box of the ball (q, radius).
  template <class F>
  void ForCells(const std::array<double, 3>& q, double radius, F&& f) const {
    std::array<int, 3> from{}, to{};
    for (int a = 0; a < 3; ++a) {
      from[a] = std::max(0, static_cast<int>(std::floor((q[a] - radius) * inv_)));
      to[a] = std::min(dims_[a] - 1, static_cast<int>(std::floor((q[a] + radius) * inv_)));
      if (from[a] > to[a]) return;
    }
    for (int z = from[2]; z <= to[2]; ++z) {
      for (int y = from[1]; y <= to[1]; ++y) {
        const int row = (z * dims_[1] + y) * dims_[0];
        for (int x = from[0]; x <= to[0]; ++x) {
          const int c = lookup_[row + x];
          if (c >= 0) f(cells_[c]);
        }
      }
    }
  }

  double inv_ = 1.0, cell_m_ = 1.0;
  std::array<int, 3> lo_{}, dims_{};
  std::array<double, 3> origin_{};
  std::vector<int> lookup_;                  // dense cell -> position in cells_, -1 = empty
  std::vector<Cell> cells_;                  // occupied cells
  std::vector<int> order_;                   // points sorted by cell (original indices)
  std::vector<std::array<double, 3>> xyz_;   // their coordinates relative to origin_
};

/// SurfaceSearch::kVoxelCells: normals of every surface point (PCL's covariance -> plane fit, from
/// the exact 2 cm ball), then r_min / r_max at each centroid by pcl::computeRSD over the points with
/// a normal within 1 cm, nearest first (as RSDEstimation's sorted search hands them over).
Result<std::vector<pcl::PrincipalRadiiRSD>> RadiiByVoxelCells(const Cloud& surface,
                                                             const std::vector<std::array<float, 3>>& centroids,
                                                             const VoschFeatureParams& params,
                                                             const std::string& context) {
  CellGrid grid;
  // Cells of the voxel size: a 2 cm ball spans 5 cells a side, a 1 cm ball 3.
  if (!CellGrid::Make(surface, params.voxel_m, &grid)) {
    auto copy = pcl::make_shared<Cloud>(surface);
    return RadiiByPclKdTree(copy, centroids, params, context);
  }
  const size_t n = surface.size();
  pcl::PointCloud<pcl::Normal> normals;
  normals.resize(n);
  std::vector<char> has_normal(n, 0);
  size_t valid = 0;
  for (size_t i = 0; i < n; ++i) {
    double count, s[3], s2[6];
    grid.BallMoments(grid.Relative(surface[i]), params.normal_radius_m, &count, s, s2);
    pcl::Normal& out = normals[i];
    if (count < 3) {  // as pcl::computePointNormal
      out.normal_x = out.normal_y = out.normal_z = out.curvature = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const double inv = 1.0 / count;
    const double mx = s[0] * inv, my = s[1] * inv, mz = s[2] * inv;
    Eigen::Matrix3f cov;
    cov(0, 0) = static_cast<float>(s2[0] * inv - mx * mx);
    cov(0, 1) = cov(1, 0) = static_cast<float>(s2[1] * inv - mx * my);
    cov(0, 2) = cov(2, 0) = static_cast<float>(s2[2] * inv - mx * mz);
    cov(1, 1) = static_cast<float>(s2[3] * inv - my * my);
    cov(1, 2) = cov(2, 1) = static_cast<float>(s2[4] * inv - my * mz);
    cov(2, 2) = static_cast<float>(s2[5] * inv - mz * mz);
    pcl::solvePlaneParameters(cov, out.normal_x, out.normal_y, out.normal_z, out.curvature);
    if (std::isfinite(out.normal_x) && std::isfinite(out.normal_y) && std::isfinite(out.normal_z)) {
      has_normal[i] = 1;
      ++valid;
    }
  }
  if (valid < 2) return TooFewNormals(valid, params, context);

  std::vector<pcl::PrincipalRadiiRSD> radii(centroids.size());
  pcl::Indices nn;
  std::vector<float> nn_d2;
  for (size_t v = 0; v < centroids.size(); ++v) {
    nn.clear();
    nn_d2.clear();
    pcl::PointXYZRGB c;
    c.x = centroids[v][0];
    c.y = centroids[v][1];
    c.z = centroids[v][2];
    grid.ForPointsWithin(grid.Relative(c), params.rsd_radius_m, [&](int i, double d2) {
      if (!has_normal[i]) return;
      nn.push_back(i);
      nn_d2.push_back(static_cast<float>(d2));
    });
    if (nn.size() >= 2) {
      const size_t nearest = size_t(std::min_element(nn_d2.begin(), nn_d2.end()) - nn_d2.begin());
      std::swap(nn[0], nn[nearest]);
      std::swap(nn_d2[0], nn_d2[nearest]);
    }
    pcl::computeRSD(normals, nn, nn_d2, params.rsd_radius_m, params.rsd_subdivisions, params.rsd_plane_radius_m,
                    radii[v], false);
  }
  return radii;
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
  std::vector<std::array<float, 3>> centroids(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    const Accum& a = cells[i];
    centroids[i] = {static_cast<float>(a.x / a.n), static_cast<float>(a.y / a.n), static_cast<float>(a.z / a.n)};
  }
  std::vector<pcl::PrincipalRadiiRSD> radii;
  if (params.surface_search == SurfaceSearch::kVoxelCells) {
    PB_ASSIGN_OR_RETURN(radii, RadiiByVoxelCells(*surface, centroids, params, context));
  } else {
    PB_ASSIGN_OR_RETURN(radii, RadiiByPclKdTree(surface, centroids, params, context));
  }
  if (radii.size() != cells.size()) {
    return InternalError(context + ": RSD returned " + std::to_string(radii.size()) + " radii for " +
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
