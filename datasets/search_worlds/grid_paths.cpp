// Shortest 8-connected paths on an occupancy grid (search_world.h: GridDistances, GridTravelTimes).
//
// The distances are the label-setting fixpoint d(c) = min over allowed steps p -> c of
// fl(d(p) + step), step = resolution or sqrt(2) * resolution, d(source) = 0: every label-setting
// order (a binary heap, the bucket queue below) gives the same doubles. The bucket queue settles
// cells in buckets of width resolution / 2: a step (>= resolution) from a cell of bucket i lands in
// bucket i + 2 or later, so the cells of one bucket cannot improve each other and each is final
// when its bucket is reached (Dial's algorithm with buckets narrower than the shortest step).
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "datasets/search_worlds/search_world.h"

namespace perceptbench::search_worlds {
namespace {

using worlds::OccupancyGrid;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The grid with a one-cell blocked border (no bounds checks) and, per padded cell, the allowed steps.
struct StepGrid {
  int width = 0, height = 0, padded_width = 0;
  std::array<int, 8> offset{};  // padded-index offset of step k (0-3 straight, 4-7 diagonal)
  std::vector<uint8_t> steps;   // bit k: step k leads to a free cell (diagonals: both side cells free)
  double straight_m = 0.0, diagonal_m = 0.0;

  int Padded(int ix, int iy) const { return (iy + 1) * padded_width + ix + 1; }
};

StepGrid MakeStepGrid(const OccupancyGrid& grid) {
  StepGrid g;
  g.width = grid.width;
  g.height = grid.height;
  g.padded_width = grid.width + 2;
  const int pw = g.padded_width;
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (int k = 0; k < 8; ++k) g.offset[k] = kDy[k] * pw + kDx[k];
  std::vector<uint8_t> free(static_cast<size_t>(pw) * (grid.height + 2), 0);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) free[g.Padded(ix, iy)] = grid.at(ix, iy) == OccupancyGrid::kFree;
  }
  g.steps.assign(free.size(), 0);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const int c = g.Padded(ix, iy);
      uint8_t bits = 0;
      for (int k = 0; k < 8; ++k) {
        bool allowed = free[c + g.offset[k]];
        // A diagonal step needs both side cells free (no corner cutting through a wall).
        if (k >= 4) allowed = allowed && free[c + kDx[k]] && free[c + kDy[k] * pw];
        if (allowed) bits |= static_cast<uint8_t>(1u << k);
      }
      g.steps[c] = bits;
    }
  }
  g.straight_m = grid.resolution_m;
  g.diagonal_m = std::sqrt(2.0) * grid.resolution_m;
  return g;
}

// Scratch of one Distances call, reused across sources.
struct Scratch {
  std::vector<double> dist;                // per padded cell, metres
  std::vector<uint8_t> settled;            // per padded cell
  std::vector<std::vector<int>> buckets;  // cells by floor(dist / bucket width)
};

// Path lengths from padded cell `source` to every padded cell into scratch->dist.
void Distances(const StepGrid& g, int source, Scratch* scratch) {
  std::vector<double>& dist = scratch->dist;
  dist.assign(g.steps.size(), kInf);
  scratch->settled.assign(g.steps.size(), 0);
  auto& buckets = scratch->buckets;
  for (auto& b : buckets) b.clear();
  const double per_bucket = 2.0 / g.straight_m;  // bucket width = resolution / 2
  auto push = [&](int cell, double d) {
    const size_t i = static_cast<size_t>(d * per_bucket);
    if (i >= buckets.size()) buckets.resize(i + 1);
    buckets[i].push_back(cell);
  };
  dist[source] = 0.0;
  push(source, 0.0);
  for (size_t i = 0; i < buckets.size(); ++i) {
    for (size_t j = 0; j < buckets[i].size(); ++j) {
      const int cell = buckets[i][j];
      if (scratch->settled[cell]) continue;
      scratch->settled[cell] = 1;
      const double d = dist[cell];
      const uint8_t bits = g.steps[cell];
      for (int k = 0; k < 8; ++k) {
        if (!(bits & (1u << k))) continue;
        const int next = cell + g.offset[k];
        const double nd = d + (k < 4 ? g.straight_m : g.diagonal_m);
        if (nd < dist[next]) {
          dist[next] = nd;
          push(next, nd);
        }
      }
    }
  }
}

}  // namespace

std::vector<double> GridDistances(const OccupancyGrid& grid, int source_ix, int source_iy) {
  const StepGrid g = MakeStepGrid(grid);
  Scratch scratch;
  Distances(g, g.Padded(source_ix, source_iy), &scratch);
  std::vector<double> dist(static_cast<size_t>(grid.width) * grid.height);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) dist[static_cast<size_t>(iy) * grid.width + ix] = scratch.dist[g.Padded(ix, iy)];
  }
  return dist;
}

std::vector<double> GridTravelTimes(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& points,
                                    double speed_m_s) {
  const size_t n = points.size();
  std::vector<double> travel(n * n, kInf);
  std::vector<int> cells(n, -1);  // padded index, -1 off the grid
  const StepGrid g = MakeStepGrid(grid);
  for (size_t i = 0; i < n; ++i) {
    int ix = 0, iy = 0;
    if (grid.CellOf(points[i], &ix, &iy)) cells[i] = g.Padded(ix, iy);
  }
  Scratch scratch;
  for (size_t a = 0; a < n; ++a) {
    if (cells[a] < 0) continue;
    Distances(g, cells[a], &scratch);
    for (size_t b = 0; b < n; ++b) {
      if (cells[b] >= 0) travel[a * n + b] = scratch.dist[cells[b]] / speed_m_s;
    }
  }
  return travel;
}

}  // namespace perceptbench::search_worlds
