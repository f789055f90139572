// CVFH from the paper's equations (p01 Sec. III-A/B). See cvfh.h and README.md (differences to
// pcl::CVFHEstimation).
#include "methods/p01_cvfh/cvfh.h"

#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "methods/api/serial_kdtree.h"

namespace perceptbench::p01 {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Bin of x in [lo, hi] among n uniform bins (clamped).
int BinOf(double x, double lo, double hi, int n) {
  const int b = static_cast<int>(std::floor((x - lo) / (hi - lo) * n));
  return std::clamp(b, 0, n - 1);
}

}  // namespace

Status CvfhOptions::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("curvature_threshold", curvature_threshold, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("region_distance_m", region_distance_m, 1e-4, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("region_angle_deg", region_angle_deg, 0.0, 90.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_region_points", min_region_points, 1, 1000000));
  PB_RETURN_IF_ERROR(params::RequireInRange("recompute_normal_radius_m", recompute_normal_radius_m, 1e-4, 1.0));
  return Status::Ok();
}

std::vector<std::vector<int>> StableRegions(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                            const CvfhOptions& options) {
  // ---- drop high-curvature points (Sec. III-B) ----
  auto kept = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  std::vector<int> kept_to_cloud;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (cloud[i].curvature > options.curvature_threshold) continue;
    kept->push_back(cloud[i]);
    kept_to_cloud.push_back(static_cast<int>(i));
  }
  std::vector<std::vector<int>> regions;
  if (kept->size() < static_cast<size_t>(std::max(options.min_region_points, 1))) return regions;
  kept->is_dense = true;

  // Same FLANN index as pcl::search::KdTree, without its per-query OpenMP region (serial_kdtree.h).
  auto tree = std::make_shared<SerialKdTree<pcl::PointNormal>>(/*sorted=*/false);
  tree->setInputCloud(kept);
  if (options.recompute_normals) {  // pcl::CVFHEstimation's behaviour (not the paper's)
    pcl::NormalEstimation<pcl::PointNormal, pcl::PointNormal> estimation;
    estimation.setRadiusSearch(options.recompute_normal_radius_m);
    estimation.setSearchMethod(tree);
    estimation.setInputCloud(kept);
    estimation.compute(*kept);  // overwrites normals and curvature only
  }

  // ---- smooth region growing, Eq. 5: p_i joins C_k if some p_j in C_k has ||p_i - p_j|| < t_d and
  // n_i . n_j > t_n. The relation is symmetric, so the regions are the connected components of the
  // "close and similar normal" graph and do not depend on the seed order (the paper seeds at random;
  // we seed in index order). ----
  const double t_n = std::cos(options.region_angle_deg * kPi / 180.0);
  const double t_d = options.region_distance_m;
  std::vector<char> processed(kept->size(), 0);
  pcl::Indices neighbours;
  std::vector<float> sq_distances;
  for (size_t seed = 0; seed < kept->size(); ++seed) {
    if (processed[seed]) continue;
    processed[seed] = 1;
    std::vector<int> queue{static_cast<int>(seed)};
    for (size_t q = 0; q < queue.size(); ++q) {
      const pcl::PointNormal& pj = (*kept)[queue[q]];
      if (tree->radiusSearch(pj, t_d, neighbours, sq_distances) <= 0) continue;
      const Eigen::Vector3f nj = pj.getNormalVector3fMap();
      for (size_t k = 0; k < neighbours.size(); ++k) {
        const int i = neighbours[k];
        if (processed[i] || !(sq_distances[k] < t_d * t_d)) continue;
        // dot > cos(t) rather than PCL's acos(dot) < t: acos of a rounding-error dot > 1 is NaN and
        // would reject identical normals.
        if (nj.dot((*kept)[i].getNormalVector3fMap()) > t_n) {
          processed[i] = 1;
          queue.push_back(i);
        }
      }
    }
    if (queue.size() < static_cast<size_t>(options.min_region_points)) continue;
    std::vector<int> region;
    region.reserve(queue.size());
    for (int i : queue) region.push_back(kept_to_cloud[i]);
    std::sort(region.begin(), region.end());
    regions.push_back(std::move(region));
  }
  std::sort(regions.begin(), regions.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  // With recompute_normals the region mean normal is still taken from `cloud` (ComputeCvfh); PCL
  // averages the recomputed normals (README).
  return regions;
}

std::vector<float> DarbouxHistogram(const pcl::PointCloud<pcl::PointNormal>& cloud, const Eigen::Vector3f& pc_f,
                                    const Eigen::Vector3f& nc_f, bool include_sdc, bool normalize_bins) {
  const int blocks = include_sdc ? 4 : 3;
  std::vector<float> h(static_cast<size_t>(blocks * kAngleBins + kViewpointBins), 0.0f);
  const Eigen::Vector3d pc = pc_f.cast<double>();
  const Eigen::Vector3d u = nc_f.cast<double>().normalized();  // u_i = n_c (Eq. 1)
  const Eigen::Vector3d view_dir = pc.normalized();            // pc / ||pc|| (Eq. 2, sensor at the origin)
  double max_sq = 0.0;
  for (const auto& p : cloud) max_sq = std::max(max_sq, (p.getVector3fMap().cast<double>() - pc).squaredNorm());
  float* alpha = h.data();
  float* phi = alpha + kAngleBins;
  float* theta = phi + kAngleBins;
  float* sdc = include_sdc ? theta + kAngleBins : nullptr;
  float* beta = theta + (include_sdc ? 2 : 1) * kAngleBins;
  int angle_count = 0;
  for (const auto& p : cloud) {
    const Eigen::Vector3d pi = p.getVector3fMap().cast<double>();
    const Eigen::Vector3d ni = p.getNormalVector3fMap().cast<double>();
    const Eigen::Vector3d dp = pi - pc;
    const double d2 = dp.squaredNorm();
    // beta and SDC are defined for every point.
    beta[BinOf(ni.dot(view_dir), -1.0, 1.0, kViewpointBins)] += 1.0f;  // cos(beta) = n_i . pc / ||pc||
    if (sdc != nullptr) sdc[BinOf(max_sq > 0 ? d2 / max_sq : 0.0, 0.0, 1.0, kAngleBins)] += 1.0f;  // Eq. 4
    // The Darboux frame (Eq. 1) is undefined at the centroid and along the normal through it.
    if (d2 <= 0.0) continue;
    const Eigen::Vector3d dir = dp / std::sqrt(d2);
    Eigen::Vector3d v = dir.cross(u);
    const double v_norm = v.norm();
    if (v_norm < 1e-12) continue;
    v /= v_norm;  // Eq. 1 writes v without normalisation; an orthonormal frame needs it (as PCL/VFH)
    const Eigen::Vector3d w = u.cross(v);
    alpha[BinOf(v.dot(ni), -1.0, 1.0, kAngleBins)] += 1.0f;                         // cos(alpha)
    phi[BinOf(u.dot(dir), -1.0, 1.0, kAngleBins)] += 1.0f;                          // cos(phi)
    theta[BinOf(std::atan2(w.dot(ni), u.dot(ni)), -kPi, kPi, kAngleBins)] += 1.0f;  // theta
    ++angle_count;
  }
  if (normalize_bins) {
    const float n_all = static_cast<float>(cloud.size());
    const float n_angle = static_cast<float>(std::max(angle_count, 1));
    for (int i = 0; i < 3 * kAngleBins; ++i) h[i] *= 100.0f / n_angle;
    for (size_t i = 3 * kAngleBins; i < h.size(); ++i) h[i] *= 100.0f / n_all;
  }
  return h;
}

Result<std::vector<DescriptorRegion>> ComputeCvfh(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                  const CvfhOptions& options) {
  if (cloud.size() < 2) return InvalidInput("CVFH: " + std::to_string(cloud.size()) + " points, need >= 2");
  std::vector<DescriptorRegion> out;
  const auto describe = [&](const std::vector<int>* indices) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    const size_t count = indices != nullptr ? indices->size() : cloud.size();
    for (size_t k = 0; k < count; ++k) {
      const auto& p = cloud[indices != nullptr ? (*indices)[k] : k];
      c += p.getVector3fMap().cast<double>();
      n += p.getNormalVector3fMap().cast<double>();
    }
    DescriptorRegion r;
    r.centroid = (c / double(count)).cast<float>();
    r.normal = n.norm() > 0 ? Eigen::Vector3f(n.normalized().cast<float>()) : Eigen::Vector3f::UnitZ();
    r.num_points = static_cast<int>(count);
    r.histogram = DarbouxHistogram(cloud, r.centroid, r.normal, /*include_sdc=*/true, options.normalize_bins);
    out.push_back(std::move(r));
  };
  const std::vector<std::vector<int>> regions = StableRegions(cloud, options);
  for (const auto& region : regions) describe(&region);
  if (out.empty()) describe(nullptr);  // no stable region: one descriptor over the whole view
  return out;
}

}  // namespace perceptbench::p01
