// The bucket-queue grid paths equal, double for double, a textbook binary-heap Dijkstra (the
// reference below) on seeded search worlds: full distance fields and the travel matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "datasets/search_worlds/search_world.h"

namespace perceptbench::search_worlds {
namespace {

using worlds::OccupancyGrid;

// 8-connected Dijkstra over free cells with a binary heap; diagonals need both side cells free.
std::vector<double> HeapDijkstraReference(const OccupancyGrid& grid, int source_ix, int source_iy) {
  const int w = grid.width, h = grid.height;
  std::vector<double> dist(static_cast<size_t>(w) * h, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  const int source = source_iy * w + source_ix;
  dist[source] = 0.0;
  heap.push({0.0, source});
  const double r = grid.resolution_m, diagonal = std::sqrt(2.0) * grid.resolution_m;
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!heap.empty()) {
    const auto [d, cell] = heap.top();
    heap.pop();
    if (d > dist[cell]) continue;
    const int x = cell % w, y = cell / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h || grid.at(nx, ny) != OccupancyGrid::kFree) continue;
      if (k >= 4 && (grid.at(nx, y) != OccupancyGrid::kFree || grid.at(x, ny) != OccupancyGrid::kFree)) continue;
      const double nd = d + (k < 4 ? r : diagonal);
      const int next = ny * w + nx;
      if (nd < dist[next]) {
        dist[next] = nd;
        heap.push({nd, next});
      }
    }
  }
  return dist;
}

TEST(GridPathsTest, TravelMatricesEqualTheHeapDijkstraOnSeededWorlds) {
  SearchWorldParams p;
  p.num_objects = 7;
  p.viewpoints_per_object = 3;
  for (uint64_t seed : {1ull, 5ull, 9ull, 23ull}) {
    Result<SearchWorld> w = MakeSearchWorld(p, seed);
    ASSERT_TRUE(w.ok()) << w.status().message();
    std::vector<Eigen::Vector2d> locations{w->start};
    locations.insert(locations.end(), w->viewpoints.begin(), w->viewpoints.end());
    const size_t n = locations.size();
    std::vector<double> reference(n * n);
    for (size_t a = 0; a < n; ++a) {
      int ix = 0, iy = 0;
      ASSERT_TRUE(w->grid.CellOf(locations[a], &ix, &iy));
      const std::vector<double> d = HeapDijkstraReference(w->grid, ix, iy);
      for (size_t b = 0; b < n; ++b) {
        int bx = 0, by = 0;
        ASSERT_TRUE(w->grid.CellOf(locations[b], &bx, &by));
        reference[a * n + b] = d[static_cast<size_t>(by) * w->grid.width + bx] / p.speed_m_s;
      }
    }
    EXPECT_EQ(w->travel_s, reference) << "seed " << seed;  // exact doubles
  }
}

TEST(GridPathsTest, DistanceFieldsEqualTheHeapDijkstraIncludingUnreachableCells) {
  SearchWorldParams p;
  p.num_obstacles = 12;
  for (uint64_t seed : {2ull, 7ull}) {
    Result<SearchWorld> w = MakeSearchWorld(p, seed);
    ASSERT_TRUE(w.ok()) << w.status().message();
    int ix = 0, iy = 0;
    ASSERT_TRUE(w->grid.CellOf(w->start, &ix, &iy));
    const std::vector<double> ours = GridDistances(w->grid, ix, iy);
    EXPECT_EQ(ours, HeapDijkstraReference(w->grid, ix, iy)) << "seed " << seed;
    size_t unreachable = 0;
    for (double d : ours) unreachable += std::isinf(d) ? 1 : 0;
    EXPECT_GT(unreachable, 0u);  // walls and obstacles: the comparison covers infinite entries too
  }
}

}  // namespace
}  // namespace perceptbench::search_worlds
