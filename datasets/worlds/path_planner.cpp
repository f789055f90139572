#include "datasets/worlds/path_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace perceptbench::worlds {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// True when every cell the segment a-b crosses (sampled at a quarter cell) keeps the clearance.
bool SegmentClear(const OccupancyGrid& g, const std::vector<float>& clear, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b, double clearance_m) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (g.resolution_m / 4))));
  for (int i = 0; i <= n; ++i) {
    int ix = 0, iy = 0;
    if (!g.CellOf(a + (b - a) * (static_cast<double>(i) / n), &ix, &iy)) return false;
    if (clear[static_cast<size_t>(iy) * g.width + ix] < clearance_m) return false;
  }
  return true;
}

}  // namespace

std::vector<float> ClearanceMap(const OccupancyGrid& g) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> d(g.cells.size(), inf);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (size_t i = 0; i < g.cells.size(); ++i) {
    if (g.cells[i] != OccupancyGrid::kFree) d[i] = 0.0f, open.push({0.0f, static_cast<int>(i)});
  }
  const float step[8] = {1, 1, 1, 1, std::sqrt(2.0f), std::sqrt(2.0f), std::sqrt(2.0f), std::sqrt(2.0f)};
  while (!open.empty()) {
    const auto [dist, i] = open.top();
    open.pop();
    if (dist > d[i]) continue;
    const int x = i % g.width, y = i / g.width;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= g.width || ny >= g.height) continue;
      const int j = ny * g.width + nx;
      const float nd = dist + step[k] * static_cast<float>(g.resolution_m);
      if (nd < d[j]) d[j] = nd, open.push({nd, j});
    }
  }
  for (float& v : d) v = std::isfinite(v) ? v : 0.0f;  // a grid without obstacles: no clearance known
  return d;
}

Result<std::vector<Eigen::Vector2d>> PlanPath(const OccupancyGrid& g, const std::vector<float>& clear,
                                              const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                              double clearance_m) {
  int sx = 0, sy = 0, gx = 0, gy = 0;
  if (!g.CellOf(start, &sx, &sy) || clear[sy * g.width + sx] < clearance_m) return NotFound("path start lacks the clearance");
  if (!g.CellOf(goal, &gx, &gy) || clear[gy * g.width + gx] < clearance_m) return NotFound("path goal lacks the clearance");
  const int s = sy * g.width + sx, goal_i = gy * g.width + gx;
  std::vector<double> cost(g.cells.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(g.cells.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto h = [&](int i) { return std::hypot(i % g.width - gx, i / g.width - gy); };
  cost[s] = 0.0;
  open.push({h(s), s});
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == goal_i) break;
    if (f - h(i) > cost[i] + 1e-9) continue;
    const int x = i % g.width, y = i / g.width;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= g.width || ny >= g.height) continue;
      const int j = ny * g.width + nx;
      if (clear[j] < clearance_m) continue;
      const double nc = cost[i] + (k < 4 ? 1.0 : std::sqrt(2.0));
      if (nc < cost[j]) cost[j] = nc, parent[j] = i, open.push({nc + h(j), j});
    }
  }
  if (parent[goal_i] < 0 && goal_i != s) return NotFound("no path keeps the clearance");
  std::vector<Eigen::Vector2d> cells;
  for (int i = goal_i; i >= 0; i = parent[i]) cells.push_back(g.CellCentre(i % g.width, i / g.width));
  std::reverse(cells.begin(), cells.end());
  cells.front() = start;
  cells.back() = goal;
  // Line-of-sight shortcuts: from each kept point, run ahead while the straight segment stays clear.
  std::vector<Eigen::Vector2d> path = {cells.front()};
  size_t i = 0;
  while (i + 1 < cells.size()) {
    size_t j = i + 1;
    while (j + 1 < cells.size() && SegmentClear(g, clear, cells[i], cells[j + 1], clearance_m)) ++j;
    path.push_back(cells[j]);
    i = j;
  }
  return path;
}

}  // namespace perceptbench::worlds
