// Shared input handling of the p03 classifiers (paper p03, "Can a 3D classifier be trained without
// field samples?"): a Sample's segment as finite PointXYZ in a gravity-aligned frame, its ground
// height, voxel downsampling and a nearest-neighbour index. PCL-light header (point cloud types only;
// the kd-tree lives behind a pointer in segment.cpp).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "methods/api/sample.h"
#include "methods/common/icp.h"

namespace perceptbench::p03 {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/// One segment ready for the p03 methods.
struct Segment {
  /// Finite points, metres. Frame: the world frame (z up, `T_world_sensor * p`) when the sample has
  /// T_world_sensor, else the sample's sensor frame unchanged (then "z" is whatever the sensor's z is).
  Cloud::Ptr points;
  /// Ground height under the segment in that frame, metres: Sample::ground_z_m when the sample has
  /// both T_world_sensor and ground_z_m (the paper takes it from the segmentation [3]); otherwise the
  /// lowest z of the segment (our stand-in when no ground is known, documented for ICP 2D).
  double ground_z_m = 0.0;
  /// True when ground_z_m came from the sample.
  bool ground_from_sample = false;
};

/// The segment of `sample`. `world_frame` false keeps the sensor frame even when T_world_sensor is
/// given (spin images / FPFH orient normals towards the sensor origin). Errors (kInvalidInput,
/// "<method>: sample \"<id>\": ..."): null cloud, fewer than `min_points` finite points, or all
/// points coincident (zero bounding box: no shape to compare).
Result<Segment> PrepareSegment(const Sample& sample, const std::string& method, size_t min_points,
                               bool world_frame = true);

/// Length of the axis-aligned bounding-box diagonal, metres (0 for an empty cloud).
double BoundingBoxDiagonal(const Cloud& cloud);

/// pcl::VoxelGrid (centroid per voxel) with `leaf_m` (0 = keep every point); then, while more than
/// `max_points` remain (0 = no cap), voxelises the input again with a leaf grown by 1.25x (starting
/// from diagonal / sqrt(max_points)). Deterministic. Never returns fewer than 1 point for a
/// non-empty input.
Cloud::Ptr VoxelDownsample(const Cloud& cloud, double leaf_m, int max_points);

/// Exact nearest-neighbour queries on a fixed cloud (a SerialKdTree, built once: pcl::KdTreeFLANN's
/// neighbours; queries are const and safe to run concurrently). Copyable (shares the tree).
class PointIndex {
 public:
  /// REQUIRES: cloud non-null and non-empty (checked).
  explicit PointIndex(Cloud::ConstPtr cloud);
  /// Index of the nearest point of the indexed cloud to (x, y, z) and its squared distance (m^2).
  void Nearest(float x, float y, float z, int* index, float* squared_distance) const;
  const Cloud& cloud() const { return *cloud_; }
  Cloud::ConstPtr cloud_ptr() const { return cloud_; }
  /// The cloud and its tree as an ICP target (AlignIcp, methods/common/icp.h).
  IcpTarget icp_target() const { return IcpTarget{cloud_, tree_}; }

 private:
  Cloud::ConstPtr cloud_;
  std::shared_ptr<SerialKdTree<pcl::PointXYZ>> tree_;
};

}  // namespace perceptbench::p03
