// Exact nearest-neighbour queries over a fixed 3D point set, Eigen only.
//
// Why not a library kd-tree: nanoflann is not a dependency, and PCL's KdTreeFLANN would pull PCL headers
// (20-60 s per translation unit) into a module that must compile in seconds. A uniform grid with
// shell-by-shell search is exact, needs ~100 lines, and is fast for the point sets metrics see (model
// points: 10^3-10^5 surface samples; reconstructions of similar size). Worst case (all points in one cell,
// or queries very far from the set) degrades to brute force, never to a wrong answer.
// ADI (bop_toolkit_lib/pose_error.py adi) uses scipy's cKDTree for the same exact query.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace perceptbench::evaluators {

/// Exact Euclidean nearest-neighbour index. Units are whatever the points use (metres in this project).
/// The index copies the points; it is immutable after construction and safe to query from many threads.
class NearestNeighborIndex {
 public:
  /// Builds the grid. `points` may be empty (then every query returns index -1 and distance +inf).
  /// REQUIRES: all points finite (checked; a non-finite point is a programmer error upstream).
  explicit NearestNeighborIndex(const std::vector<Eigen::Vector3d>& points);

  /// Index into the constructor's `points` of the closest point to `query`, or -1 if the set is empty
  /// (distance +inf) or the query is not finite (distance NaN). The distance is exact; which of several
  /// equidistant points is returned is unspecified.
  int Nearest(const Eigen::Vector3d& query, double* distance = nullptr) const;

  /// Distance to the closest point; +inf for an empty set, NaN for a non-finite query.
  double NearestDistance(const Eigen::Vector3d& query) const;

  size_t size() const { return points_.size(); }

 private:
  int64_t CellIndex(int ix, int iy, int iz) const;

  std::vector<Eigen::Vector3d> points_;  // sorted by cell, see cell_start_
  std::vector<int> original_index_;      // points_[i] was input point original_index_[i]
  std::vector<int> cell_start_;          // points of cell c: [cell_start_[c], cell_start_[c + 1])
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_size_ = 1.0;
  int dims_[3] = {1, 1, 1};
};

}  // namespace perceptbench::evaluators
