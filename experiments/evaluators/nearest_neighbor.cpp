#include "experiments/evaluators/nearest_neighbor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench::evaluators {
namespace {

// Grid sizing: surface samples of n points over a box of largest side L fill ~ (L / cell)^2 cells, so
// cell = 2 L / sqrt(n) gives ~4 points per occupied cell. The total cell count is capped at
// kMaxCellsPerPoint * n (+ a small constant) so memory stays O(n) for volumetric clouds.
constexpr double kMaxCellsPerPoint = 4.0;
constexpr double kMinCellCount = 64.0;

}  // namespace

NearestNeighborIndex::NearestNeighborIndex(const std::vector<Eigen::Vector3d>& points) {
  const size_t n = points.size();
  if (n == 0) {
    cell_start_ = {0, 0};
    return;
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points) {
    PB_CHECK(p.allFinite()) << "NearestNeighborIndex: non-finite point";
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d extent = hi - lo;
  const double largest = extent.maxCoeff();
  origin_ = lo;
  if (largest <= 0.0) {
    cell_size_ = 1.0;  // all points coincide: one cell
  } else {
    cell_size_ = 2.0 * largest / std::sqrt(static_cast<double>(n));
    const double max_cells = kMaxCellsPerPoint * static_cast<double>(n) + kMinCellCount;
    for (;;) {
      double cells = 1.0;
      for (int a = 0; a < 3; ++a) cells *= std::floor(extent[a] / cell_size_) + 1.0;
      if (cells <= max_cells) break;
      cell_size_ *= 1.25;
    }
  }
  for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::floor(extent[a] / cell_size_)) + 1;

  const int64_t num_cells = int64_t{dims_[0]} * dims_[1] * dims_[2];
  std::vector<int64_t> cell_of(n);
  std::vector<int> count(static_cast<size_t>(num_cells) + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = std::clamp(static_cast<int>(std::floor((points[i][a] - origin_[a]) / cell_size_)), 0, dims_[a] - 1);
    }
    cell_of[i] = CellIndex(c[0], c[1], c[2]);
    ++count[static_cast<size_t>(cell_of[i]) + 1];
  }
  cell_start_.assign(count.size(), 0);
  for (size_t c = 1; c < count.size(); ++c) cell_start_[c] = cell_start_[c - 1] + count[c];
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  points_.resize(n);
  original_index_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int slot = fill[static_cast<size_t>(cell_of[i])]++;
    points_[slot] = points[i];
    original_index_[slot] = static_cast<int>(i);
  }
}

int64_t NearestNeighborIndex::CellIndex(int ix, int iy, int iz) const {
  return (int64_t{iz} * dims_[1] + iy) * dims_[0] + ix;
}

int NearestNeighborIndex::Nearest(const Eigen::Vector3d& query, double* distance) const {
  double best_sq = std::numeric_limits<double>::infinity();
  int best = -1;
  if (points_.empty() || !query.allFinite()) {
    if (distance) *distance = points_.empty() ? best_sq : std::numeric_limits<double>::quiet_NaN();
    return -1;
  }
  // Cell of the query, clamped into the grid. For a cell at Chebyshev ring k >= 1 around this cell, every
  // point in it is at least (k - 1) * cell_size_ away from the query along one axis (also when the query is
  // outside the grid and was clamped), so after ring r all unvisited points are >= r * cell_size_ away.
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((query[a] - origin_[a]) / cell_size_);
    c[a] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(dims_[a] - 1)));
  }
  const int max_ring = std::max({dims_[0], dims_[1], dims_[2]});
  auto visit = [&](int ix, int iy, int iz) {
    const size_t cell = static_cast<size_t>(CellIndex(ix, iy, iz));
    for (int i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) {
      const double d_sq = (points_[i] - query).squaredNorm();
      if (d_sq < best_sq || (d_sq == best_sq && original_index_[i] < best)) {
        best_sq = d_sq;
        best = original_index_[i];
      }
    }
  };
  for (int r = 0; r <= max_ring; ++r) {
    const int x0 = std::max(c[0] - r, 0), x1 = std::min(c[0] + r, dims_[0] - 1);
    const int y0 = std::max(c[1] - r, 0), y1 = std::min(c[1] + r, dims_[1] - 1);
    for (int ix = x0; ix <= x1; ++ix) {
      for (int iy = y0; iy <= y1; ++iy) {
        const bool on_shell_xy = std::abs(ix - c[0]) == r || std::abs(iy - c[1]) == r;
        if (on_shell_xy) {
          const int z0 = std::max(c[2] - r, 0), z1 = std::min(c[2] + r, dims_[2] - 1);
          for (int iz = z0; iz <= z1; ++iz) visit(ix, iy, iz);
        } else {
          if (c[2] - r >= 0) visit(ix, iy, c[2] - r);
          if (r > 0 && c[2] + r < dims_[2]) visit(ix, iy, c[2] + r);
        }
      }
    }
    const double bound = r * cell_size_;
    if (best >= 0 && best_sq <= bound * bound) break;
  }
  if (distance) *distance = std::sqrt(best_sq);
  return best;
}

double NearestNeighborIndex::NearestDistance(const Eigen::Vector3d& query) const {
  double d = 0.0;
  Nearest(query, &d);
  return d;
}

}  // namespace perceptbench::evaluators
