// The finite-data boundary (reference/reliability.md G3): every cloud handed to a PCL algorithm goes
// through CheckCloudForAlgorithm or SanitizeCloud first.
//
// Why: PCL trusts `is_dense` (removeNaNFromPointCloud does nothing when it is wrongly true, #2870),
// ICP segfaults on NaN (#2387), Feature::compute on an empty cloud logs and returns nothing, and
// NaN normals silently break VFH (#1239). "Finite" here means x, y, z finite for point types with
// coordinates, and normal_x/y/z finite as well for types with normals (pcl::Normal: normals only).
//
// Errors are kInvalidInput and the message starts with the algorithm name; an empty (or too small)
// input says "empty_input" so the caller can record that outcome in the sample's result row.
//
// Instantiated for pcl::PointXYZ, PointXYZI, PointXYZL, PointXYZRGB, PointXYZRGBA, PointXYZRGBL,
// PointNormal, PointXYZRGBNormal and Normal (datasets/clouds/cloud_check.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace pcl {
struct PointXYZ;
struct PointXYZI;
struct PointXYZL;
struct PointXYZRGB;
struct PointXYZRGBA;
struct PointXYZRGBL;
struct PointNormal;
struct PointXYZRGBNormal;
struct Normal;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace perceptbench {

/// What an algorithm needs from its input cloud.
struct CloudRequirements {
  size_t min_points = 1;           // fewer finite points -> "empty_input" error
  bool require_organized = false;  // height > 1 (e.g. integral-image normals, organized segmentation)
  /// true only for algorithms that skip non-finite points themselves (organized-cloud methods);
  /// even then a cloud whose is_dense flag is true while holding non-finite points is rejected.
  bool allow_non_finite = false;
};

/// Checks, without modifying, that `cloud` meets `req`: width x height == size, enough finite
/// points, no non-finite point (unless allowed), is_dense not claiming more than the data holds.
template <typename PointT>
Status CheckCloudForAlgorithm(const pcl::PointCloud<PointT>& cloud, const char* algorithm,
                              const CloudRequirements& req = {});

struct SanitizeOptions {
  /// true: an organized input keeps width x height; non-finite points stay in place with x/y/z (and
  /// normals) set to quiet NaN, is_dense = false. false: non-finite points are removed and the
  /// output is unorganized (height 1). Unorganized inputs always have them removed.
  bool keep_organized = false;
  size_t min_points = 1;  // fewer finite points -> "empty_input" error
};

struct SanitizeReport {
  size_t input_points = 0;
  size_t finite_points = 0;
  size_t output_points = 0;
  bool organized = false;  // the output's organisation
  bool is_dense = false;   // the output's (recomputed) flag
  /// For each output point, its index in the input (identity when organisation is kept).
  std::vector<int> source_indices;
};

/// Writes a cleaned copy of `in` to `*out` (which may be `&in`) and recomputes is_dense. Fails with
/// "empty_input" when fewer than options.min_points finite points remain (then `*out` is untouched).
template <typename PointT>
Result<SanitizeReport> SanitizeCloud(const pcl::PointCloud<PointT>& in, pcl::PointCloud<PointT>* out,
                                     const SanitizeOptions& options = {}, const char* algorithm = "sanitize");

/// Number of finite points (definition above).
template <typename PointT>
size_t CountFinitePoints(const pcl::PointCloud<PointT>& cloud);

/// Sets cloud.is_dense from the data; returns the new value.
template <typename PointT>
bool RecomputeIsDense(pcl::PointCloud<PointT>& cloud);

}  // namespace perceptbench
