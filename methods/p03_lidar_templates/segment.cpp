// Input handling shared by the p03 classifiers (see segment.h). The one p03 translation unit with
// pcl::VoxelGrid (precompiled PointXYZ instantiation); the kd-tree is methods/api's SerialKdTree.
#include "methods/p03_lidar_templates/segment.h"

#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"
#include "methods/api/input_check.h"
#include "methods/api/serial_kdtree.h"

namespace perceptbench::p03 {

PointIndex::PointIndex(Cloud::ConstPtr cloud) : cloud_(std::move(cloud)) {
  PB_CHECK(cloud_ != nullptr && !cloud_->empty()) << "PointIndex needs a non-empty cloud";
  tree_ = std::make_shared<SerialKdTree<pcl::PointXYZ>>(/*sorted=*/false);
  tree_->setInputCloud(cloud_);
}

void PointIndex::Nearest(float x, float y, float z, int* index, float* squared_distance) const {
  if (tree_->Nearest(Eigen::Vector3f(x, y, z), index, squared_distance)) return;
  // Only for a non-finite query (the tree is non-empty): a linear scan.
  float best = std::numeric_limits<float>::infinity();
  int best_i = 0;
  for (size_t i = 0; i < cloud_->size(); ++i) {
    const auto& p = (*cloud_)[i];
    const float d = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) + (p.z - z) * (p.z - z);
    if (d < best) {
      best = d;
      best_i = static_cast<int>(i);
    }
  }
  *index = best_i;
  *squared_distance = best;
}

double BoundingBoxDiagonal(const Cloud& cloud) {
  if (cloud.empty()) return 0.0;
  Eigen::Vector3f lo = cloud[0].getVector3fMap(), hi = lo;
  for (const auto& p : cloud) {
    lo = lo.cwiseMin(p.getVector3fMap());
    hi = hi.cwiseMax(p.getVector3fMap());
  }
  return static_cast<double>((hi - lo).norm());
}

Result<Segment> PrepareSegment(const Sample& sample, const std::string& method, size_t min_points, bool world_frame) {
  PB_ASSIGN_OR_RETURN(const auto finite, FiniteCloudCopy(sample, method, min_points));
  Segment segment;
  segment.points = pcl::make_shared<Cloud>();
  segment.points->reserve(finite->size());
  const bool to_world = world_frame && sample.T_world_sensor.has_value();
  const Eigen::Isometry3d T = to_world ? *sample.T_world_sensor : Eigen::Isometry3d::Identity();
  for (const auto& p : *finite) {
    const Eigen::Vector3d w = T * Eigen::Vector3d(p.x, p.y, p.z);
    segment.points->push_back(pcl::PointXYZ(static_cast<float>(w.x()), static_cast<float>(w.y()),
                                            static_cast<float>(w.z())));
  }
  segment.points->width = static_cast<uint32_t>(segment.points->size());
  segment.points->height = 1;
  segment.points->is_dense = true;
  if (!(BoundingBoxDiagonal(*segment.points) > 0.0)) {
    return InvalidInput(method + ": sample \"" + sample.id + "\": empty_input: all " +
                        std::to_string(segment.points->size()) + " points coincide (no shape)");
  }
  if (to_world && sample.ground_z_m.has_value() && std::isfinite(*sample.ground_z_m)) {
    segment.ground_z_m = *sample.ground_z_m;
    segment.ground_from_sample = true;
  } else {
    float lowest = std::numeric_limits<float>::infinity();
    for (const auto& p : *segment.points) lowest = std::min(lowest, p.z);
    segment.ground_z_m = lowest;
  }
  return segment;
}

namespace {

Cloud::Ptr VoxelOnce(const Cloud::ConstPtr& cloud, double leaf_m) {
  auto out = pcl::make_shared<Cloud>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(cloud);
  const float leaf = static_cast<float>(leaf_m);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*out);
  if (out->empty()) *out = *cloud;  // PCL leaves the output empty on some failures (leaf too small)
  return out;
}

}  // namespace

Cloud::Ptr VoxelDownsample(const Cloud& cloud, double leaf_m, int max_points) {
  auto input = pcl::make_shared<Cloud>(cloud);
  Cloud::Ptr out = leaf_m > 0.0 ? VoxelOnce(input, leaf_m) : input;
  if (max_points <= 0 || static_cast<int>(out->size()) <= max_points) return out;
  const double diagonal = std::max(BoundingBoxDiagonal(cloud), 1e-9);
  double leaf = std::max(leaf_m, diagonal / std::sqrt(static_cast<double>(max_points)));
  for (int attempt = 0; attempt < 60; ++attempt) {
    out = VoxelOnce(input, leaf);
    if (static_cast<int>(out->size()) <= max_points) break;
    leaf *= 1.25;
  }
  return out;
}

}  // namespace perceptbench::p03
