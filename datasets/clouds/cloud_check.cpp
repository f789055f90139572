#include "datasets/clouds/cloud_check.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>

namespace perceptbench {
namespace {

template <typename PointT>
bool IsFinitePoint(const PointT& p) {
  if constexpr (pcl::traits::has_xyz_v<PointT>) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  }
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    if (!std::isfinite(p.normal_x) || !std::isfinite(p.normal_y) || !std::isfinite(p.normal_z)) return false;
  }
  return true;
}

template <typename PointT>
void SetNaN(PointT* p) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  if constexpr (pcl::traits::has_xyz_v<PointT>) p->x = p->y = p->z = kNaN;
  if constexpr (pcl::traits::has_normal_v<PointT>) p->normal_x = p->normal_y = p->normal_z = kNaN;
}

std::string EmptyInput(const char* algorithm, size_t finite, size_t total, size_t needed) {
  return std::string(algorithm) + ": empty_input: " + std::to_string(finite) + " finite of " +
         std::to_string(total) + " points, needs at least " + std::to_string(needed);
}

}  // namespace

template <typename PointT>
size_t CountFinitePoints(const pcl::PointCloud<PointT>& cloud) {
  size_t n = 0;
  for (const auto& p : cloud.points) n += IsFinitePoint(p) ? 1 : 0;
  return n;
}

template <typename PointT>
bool RecomputeIsDense(pcl::PointCloud<PointT>& cloud) {
  cloud.is_dense = CountFinitePoints(cloud) == cloud.size();
  return cloud.is_dense;
}

template <typename PointT>
Status CheckCloudForAlgorithm(const pcl::PointCloud<PointT>& cloud, const char* algorithm,
                              const CloudRequirements& req) {
  const std::string name(algorithm);
  if (size_t(cloud.width) * cloud.height != cloud.size()) {
    return InvalidInput(name + ": cloud width x height (" + std::to_string(cloud.width) + " x " +
                        std::to_string(cloud.height) + ") != size " + std::to_string(cloud.size()));
  }
  if (req.require_organized && cloud.height <= 1) {
    return InvalidInput(name + ": needs an organized cloud, got " + std::to_string(cloud.width) + " x " +
                        std::to_string(cloud.height));
  }
  size_t finite = 0;
  size_t first_bad = cloud.size();
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (IsFinitePoint(cloud[i])) {
      ++finite;
    } else if (first_bad == cloud.size()) {
      first_bad = i;
    }
  }
  const size_t needed = std::max<size_t>(req.min_points, 1);
  if (finite < needed) return InvalidInput(EmptyInput(algorithm, finite, cloud.size(), needed));
  if (finite != cloud.size()) {
    if (cloud.is_dense) {
      return InvalidInput(name + ": is_dense is true but point " + std::to_string(first_bad) +
                          " is not finite (" + std::to_string(cloud.size() - finite) + " non-finite)");
    }
    if (!req.allow_non_finite) {
      return InvalidInput(name + ": " + std::to_string(cloud.size() - finite) + " of " +
                          std::to_string(cloud.size()) + " points are not finite (first at index " +
                          std::to_string(first_bad) + "); sanitize first");
    }
  }
  return Status::Ok();
}

template <typename PointT>
Result<SanitizeReport> SanitizeCloud(const pcl::PointCloud<PointT>& in, pcl::PointCloud<PointT>* out,
                                     const SanitizeOptions& options, const char* algorithm) {
  PB_CHECK(out != nullptr);
  if (size_t(in.width) * in.height != in.size()) {
    return InvalidInput(std::string(algorithm) + ": cloud width x height (" + std::to_string(in.width) + " x " +
                        std::to_string(in.height) + ") != size " + std::to_string(in.size()));
  }
  SanitizeReport report;
  report.input_points = in.size();
  report.finite_points = CountFinitePoints(in);
  const size_t needed = std::max<size_t>(options.min_points, 1);
  if (report.finite_points < needed) {
    return InvalidInput(EmptyInput(algorithm, report.finite_points, in.size(), needed));
  }
  pcl::PointCloud<PointT> result;
  result.header = in.header;
  result.sensor_origin_ = in.sensor_origin_;
  result.sensor_orientation_ = in.sensor_orientation_;
  if (options.keep_organized && in.height > 1) {
    result.points = in.points;
    result.width = in.width;
    result.height = in.height;
    report.source_indices.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      report.source_indices[i] = static_cast<int>(i);
      if (!IsFinitePoint(result.points[i])) SetNaN(&result.points[i]);
    }
    result.is_dense = report.finite_points == in.size();
  } else {
    result.points.reserve(report.finite_points);
    report.source_indices.reserve(report.finite_points);
    for (size_t i = 0; i < in.size(); ++i) {
      if (!IsFinitePoint(in[i])) continue;
      result.points.push_back(in[i]);
      report.source_indices.push_back(static_cast<int>(i));
    }
    result.width = static_cast<uint32_t>(result.points.size());
    result.height = 1;
    result.is_dense = true;
  }
  report.output_points = result.size();
  report.organized = result.height > 1;
  report.is_dense = result.is_dense;
  *out = std::move(result);
  return report;
}

#define PB_INSTANTIATE_CLOUD_CHECK(T)                                                                 \
  template Status CheckCloudForAlgorithm(const pcl::PointCloud<T>&, const char*, const CloudRequirements&); \
  template Result<SanitizeReport> SanitizeCloud(const pcl::PointCloud<T>&, pcl::PointCloud<T>*,          \
                                                const SanitizeOptions&, const char*);                     \
  template size_t CountFinitePoints(const pcl::PointCloud<T>&);                                           \
  template bool RecomputeIsDense(pcl::PointCloud<T>&);

PB_INSTANTIATE_CLOUD_CHECK(pcl::PointXYZ)
PB_INSTANTIATE_CLOUD_CHECK(pcl::PointXYZI)
PB_INSTANTIATE_CLOUD_CHECK(pcl::PointXYZL)
PB_INSTANTIATE_CLOUD_CHECK(pcl::PointXYZRGB)
PB_INSTANTIATE_CLOUD_CHECK(pcl::PointXYZRGBA)
PB_INSTANTIATE_CLOUD_CHECK(pcl::PointXYZRGBL)
PB_INSTANTIATE_CLOUD_CHECK(pcl::PointNormal)
PB_INSTANTIATE_CLOUD_CHECK(pcl::PointXYZRGBNormal)
PB_INSTANTIATE_CLOUD_CHECK(pcl::Normal)

#undef PB_INSTANTIATE_CLOUD_CHECK

}  // namespace perceptbench
