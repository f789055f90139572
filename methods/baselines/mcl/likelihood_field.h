// The likelihood field of an occupancy grid (Thrun, Burgard and Fox, Probabilistic Robotics, Sec.
// 6.4): per cell the Euclidean distance to the nearest occupied cell centre, computed exactly with
// the two-pass squared distance transform of Felzenszwalb and Huttenlocher ("Distance Transforms of
// Sampled Functions", Theory of Computing 2012), capped at a maximum distance.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "datasets/worlds/occupancy_grid.h"

namespace perceptbench {

class LikelihoodField {
 public:
  /// REQUIRES: grid.width, grid.height > 0 and cells.size() == width * height (checked).
  LikelihoodField(const worlds::OccupancyGrid& grid, double max_distance_m);
  /// Distance (metres) from world `xy` to the nearest occupied cell centre, at most max_distance_m;
  /// max_distance_m outside the grid and over unknown cells (ROS amcl's rule for points off the map).
  double DistanceAt(const Eigen::Vector2d& xy) const;
  double max_distance_m() const { return max_distance_m_; }

 private:
  Eigen::Vector2d origin_;
  double resolution_m_ = 0.0;
  int width_ = 0, height_ = 0;
  double max_distance_m_ = 0.0;
  std::vector<float> distance_m_;  // row-major as the grid; max_distance_m_ over unknown cells
};

/// 1D squared Euclidean distance transform of f (Felzenszwalb and Huttenlocher, Algorithm DT(f)):
/// d(p) = min_q ((p - q)^2 + f(q)), with f(q) = +infinity for non-sites (use a large finite value).
std::vector<double> SquaredDistanceTransform1d(const std::vector<double>& f);

}  // namespace perceptbench
