#include "methods/p14_gng/graph_tools.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "datasets/core/check.h"

namespace perceptbench::p14 {
namespace {

/// Sorted, de-duplicated adjacency lists.
std::vector<std::vector<int>> Adjacency(int num_vertices, const std::vector<Eigen::Vector2i>& edges) {
  std::vector<std::vector<int>> adj(num_vertices);
  for (const Eigen::Vector2i& e : edges) {
    PB_CHECK(e[0] >= 0 && e[0] < num_vertices && e[1] >= 0 && e[1] < num_vertices)
        << "edge (" << e[0] << ", " << e[1] << ") out of range for " << num_vertices << " vertices";
    if (e[0] == e[1]) continue;
    adj[e[0]].push_back(e[1]);
    adj[e[1]].push_back(e[0]);
  }
  for (auto& list : adj) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return adj;
}

}  // namespace

std::vector<Eigen::Vector3i> CliqueTriangles(int num_vertices, const std::vector<Eigen::Vector2i>& edges) {
  const std::vector<std::vector<int>> adj = Adjacency(num_vertices, edges);
  std::vector<Eigen::Vector3i> triangles;
  for (int a = 0; a < num_vertices; ++a) {
    for (const int b : adj[a]) {
      if (b <= a) continue;
      // c > b adjacent to both a and b: intersect the sorted lists above b.
      auto ia = std::upper_bound(adj[a].begin(), adj[a].end(), b);
      auto ib = std::upper_bound(adj[b].begin(), adj[b].end(), b);
      while (ia != adj[a].end() && ib != adj[b].end()) {
        if (*ia < *ib) {
          ++ia;
        } else if (*ib < *ia) {
          ++ib;
        } else {
          triangles.emplace_back(a, b, *ia);
          ++ia;
          ++ib;
        }
      }
    }
  }
  return triangles;  // generated in lexicographic order
}

void OrientTowards(const std::vector<Eigen::Vector3f>& vertices, const Eigen::Vector3f& viewpoint,
                   std::vector<Eigen::Vector3i>* triangles) {
  for (Eigen::Vector3i& t : *triangles) {
    const Eigen::Vector3f& a = vertices[t[0]];
    const Eigen::Vector3f n = (vertices[t[1]] - a).cross(vertices[t[2]] - a);
    if (n.dot(viewpoint - a) < 0.0f) std::swap(t[1], t[2]);
  }
}

std::vector<float> MeanShortestPathLengths(const std::vector<Eigen::Vector3f>& vertices,
                                           const std::vector<Eigen::Vector2i>& edges) {
  const int n = static_cast<int>(vertices.size());
  const std::vector<std::vector<int>> adj = Adjacency(n, edges);
  std::vector<std::vector<double>> weight(n);
  for (int v = 0; v < n; ++v) {
    for (const int u : adj[v]) weight[v].push_back(static_cast<double>((vertices[v] - vertices[u]).norm()));
  }
  std::vector<float> mean(n, 0.0f);
  std::vector<double> dist(n);
  using Item = std::pair<double, int>;
  for (int s = 0; s < n; ++s) {
    std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    dist[s] = 0.0;
    heap.emplace(0.0, s);
    double sum = 0.0;
    int reached = 0;
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > dist[v]) continue;
      if (v != s) {
        sum += d;
        ++reached;
      }
      for (size_t k = 0; k < adj[v].size(); ++k) {
        const int u = adj[v][k];
        const double nd = d + weight[v][k];
        if (nd < dist[u]) {
          dist[u] = nd;
          heap.emplace(nd, u);
        }
      }
    }
    mean[s] = reached > 0 ? static_cast<float>(sum / reached) : 0.0f;
  }
  return mean;
}

}  // namespace perceptbench::p14
