// Exact single nearest neighbour in 3D, the hot path of ICP (every iteration pairs each source point
// with its nearest target point) and of inlier counting.
//
// The tree is FLANN's KDTreeSingleIndex as pcl::KdTreeFLANN builds it (15 points per leaf, split
// by FLANN's middleSplit and planeSplit, points reordered by leaf), searched in FLANN's order with
// FLANN's incremental cell distances and its float arithmetic, so every query returns the same point
// (ties included: the first found at the smallest distance) and the same squared distance as
// KDTreeSingleIndex::findNeighbors with a one-point result set. What differs is the cost: no heap
// allocation, virtual call or result-set bookkeeping per query (FLANN allocates its per-axis
// distance vector on every call), x / y / z stored together per point.
#pragma once

#include <array>
#include <vector>

namespace perceptbench {

class NearestPointTree {
 public:
  static constexpr int kLeafSize = 15;  // pcl::KdTreeFLANN's KDTreeSingleIndexParams(15)

  /// Indexes the rows of `xyz` (row-major n x 3: x0 y0 z0 x1 ...; all finite).
  explicit NearestPointTree(const std::vector<float>& xyz);

  /// The nearest row to `query` and its squared distance (m^2 for metres). False when empty.
  bool Nearest(const float query[3], int* row, float* squared_distance) const;
  /// The same search started with `bound_squared` as the best distance so far: the nearest row if its
  /// squared distance is below the bound, else false. Subtrees farther than the bound are skipped, so
  /// a bound just above a known point's distance (ICP: the previous iteration's neighbour) saves most
  /// of the backtracking. The answer is Nearest's whenever that one is below the bound with a margin
  /// above the float rounding of the search's cell distances (a relative 1e-4 is ample): every point
  /// at the smallest distance is then visited in the same order.
  bool NearestBelow(const float query[3], float bound_squared, int* row, float* squared_distance) const;

  /// NearestBelow that also certifies the rest: `other_squared` is a lower bound on the squared
  /// distance of every other row (the second-nearest row's, or the bound when no other row lies below
  /// it; up to the float rounding of the cell distances, a relative ~1e-6). The nearest row is
  /// NearestBelow's (ties included). A query that moves by less than half the gap
  /// sqrt(other) - sqrt(nearest) keeps that nearest row, so ICP can skip its search.
  bool NearestTwoBelow(const float query[3], float bound_squared, int* row, float* squared_distance,
                       float* other_squared) const;

  int size() const { return static_cast<int>(row_.size()); }

  /// The squared distance as the search computes it (float, summed x, y, z: FLANN's L2_Simple).
  static float SquaredDistance(const float a[3], const float b[3]) {
    float dist = 0.0f;
    for (int d = 0; d < 3; ++d) {
      const float diff = a[d] - b[d];
      dist += diff * diff;
    }
    return dist;
  }

 private:
  struct Interval {
    float low, high;
  };
  using Box = std::array<Interval, 3>;
  struct Node {
    int child1 = -1, child2 = -1;  // -1: a leaf over [left, right) of the reordered points
    int left = 0, right = 0;
    int divfeat = 0;
    float divlow = 0.0f, divhigh = 0.0f;  // child1's upper bound and child2's lower bound along divfeat
  };
  // FLANN's descent at an inner node: the child nearer the query first, the squared distance to the cut.
  struct Split {
    int first, second;
    float cut_dist;
  };
  static Split SplitOf(const Node& node, const float q[3]);
  int DivideTree(int left, int right, Box* box);
  void MiddleSplit(int* ind, int count, int* index, int* cutfeat, float* cutval, const Box& box) const;
  void PlaneSplit(int* ind, int count, int cutfeat, float cutval, int* lim1, int* lim2) const;
  void ComputeMinMax(const int* ind, int count, int dim, float* min_elem, float* max_elem) const;
  void SearchLevel(int node, const float q[3], float mindistsq, float dists[3], float* best, int* best_index) const;
  // SearchLevel keeping the second-smallest distance too, pruning by it.
  void SearchLevelTwo(int node, const float q[3], float mindistsq, float dists[3], float* best, int* best_index,
                      float* second) const;
  // The squared distances of the query to the root box, per axis and summed (FLANN's initial distances).
  float InitialDistances(const float q[3], float dists[3]) const;

  const std::vector<float>* input_ = nullptr;  // only while building
  std::vector<int> row_;                       // tree order -> row of the input (FLANN's vind_)
  std::vector<float> points_;                  // reordered rows, 3 floats each
  std::vector<Node> nodes_;
  Box root_box_{};
};

}  // namespace perceptbench
