// Exact nearest-neighbour queries over a fixed 3D point set: a nanoflann kd-tree (header-only,
// Debian libnanoflann-dev), exact search (eps = 0).
//
// Why a kd-tree: the metrics query it with points far from the set (ADI and VSD-related scoring of a
// wrong pose, Chamfer distances of a bad reconstruction); a kd-tree's branch-and-bound stays
// logarithmic there, where a uniform grid has to visit every cell. nanoflann keeps this module free
// of PCL (PCL's KdTreeFLANN would pull 20-60 s of headers into every translation unit here).
// ADI (bop_toolkit_lib/pose_error.py adi) uses scipy's cKDTree for the same exact query.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace perceptbench::evaluators {

/// Exact Euclidean nearest-neighbour index. Units are whatever the points use (metres in this project).
/// The index copies the points; it is immutable after construction and safe to query from many threads.
class NearestNeighborIndex {
 public:
  /// Builds the tree. `points` may be empty (then every query returns index -1 and distance +inf).
  /// REQUIRES: all points finite (checked; a non-finite point is a programmer error upstream).
  explicit NearestNeighborIndex(const std::vector<Eigen::Vector3d>& points);
  ~NearestNeighborIndex();
  NearestNeighborIndex(NearestNeighborIndex&&) noexcept;
  NearestNeighborIndex& operator=(NearestNeighborIndex&&) noexcept;

  /// Index into the constructor's `points` of the closest point to `query`, or -1 if the set is empty
  /// (distance +inf) or the query is not finite (distance NaN). The distance is exact (the Euclidean
  /// norm of the difference, in double); which of several equidistant points is returned is unspecified.
  int Nearest(const Eigen::Vector3d& query, double* distance = nullptr) const;

  /// Distance to the closest point; +inf for an empty set, NaN for a non-finite query.
  double NearestDistance(const Eigen::Vector3d& query) const;

  size_t size() const;

 private:
  struct Tree;  // nanoflann's types stay in nearest_neighbor.cpp
  std::unique_ptr<Tree> tree_;
};

}  // namespace perceptbench::evaluators
