#include "methods/baselines/mcl/likelihood_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench {

std::vector<double> SquaredDistanceTransform1d(const std::vector<double>& f) {
  const int n = static_cast<int>(f.size());
  std::vector<double> d(n);
  if (n == 0) return d;
  std::vector<int> v(n);         // locations of the parabolas of the lower envelope
  std::vector<double> z(n + 1);  // boundaries between them
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
  return d;
}

LikelihoodField::LikelihoodField(const worlds::OccupancyGrid& grid, double max_distance_m)
    : origin_(grid.origin),
      resolution_m_(grid.resolution_m),
      width_(grid.width),
      height_(grid.height),
      max_distance_m_(max_distance_m) {
  PB_CHECK(width_ > 0 && height_ > 0 && grid.cells.size() == size_t(width_) * height_) << "malformed occupancy grid";
  // Squared distances in cells; "infinity" is a finite value larger than any in-grid distance.
  const double far = double(width_) * width_ + double(height_) * height_ + 1.0;
  std::vector<double> sq(size_t(width_) * height_);
  for (size_t i = 0; i < sq.size(); ++i) sq[i] = grid.cells[i] == worlds::OccupancyGrid::kOccupied ? 0.0 : far;
  std::vector<double> line;
  for (int x = 0; x < width_; ++x) {  // columns
    line.resize(height_);
    for (int y = 0; y < height_; ++y) line[y] = sq[size_t(y) * width_ + x];
    const std::vector<double> d = SquaredDistanceTransform1d(line);
    for (int y = 0; y < height_; ++y) sq[size_t(y) * width_ + x] = d[y];
  }
  for (int y = 0; y < height_; ++y) {  // rows
    line.assign(sq.begin() + size_t(y) * width_, sq.begin() + size_t(y + 1) * width_);
    const std::vector<double> d = SquaredDistanceTransform1d(line);
    std::copy(d.begin(), d.end(), sq.begin() + size_t(y) * width_);
  }
  distance_m_.resize(sq.size());
  for (size_t i = 0; i < sq.size(); ++i) {
    const double m = std::sqrt(sq[i]) * resolution_m_;
    const bool unknown = grid.cells[i] == worlds::OccupancyGrid::kUnknown;
    distance_m_[i] = float(unknown ? max_distance_m_ : std::min(m, max_distance_m_));
  }
}

double LikelihoodField::DistanceAt(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d c = (xy - origin_) / resolution_m_;
  if (!(c.x() >= 0.0 && c.y() >= 0.0 && c.x() < width_ && c.y() < height_)) return max_distance_m_;
  return distance_m_[size_t(int(c.y())) * width_ + int(c.x())];
}

}  // namespace perceptbench
