// NearestPointTree (nearest_point_tree.h): FLANN 1.9's KDTreeSingleIndex (divideTree, middleSplit,
// planeSplit, computeInitialDistances, searchLevel with eps 0) for 3 float dimensions and L2_Simple,
// transcribed step for step so that queries agree with FLANN exactly.
#include "methods/api/nearest_point_tree.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace perceptbench {

NearestPointTree::NearestPointTree(const std::vector<float>& xyz) {
  const int n = static_cast<int>(xyz.size() / 3);
  if (n == 0) return;
  input_ = &xyz;
  row_.resize(n);
  std::iota(row_.begin(), row_.end(), 0);
  for (int d = 0; d < 3; ++d) {
    root_box_[d] = {xyz[d], xyz[d]};
    for (int i = 1; i < n; ++i) {
      root_box_[d].low = std::min(root_box_[d].low, xyz[3 * i + d]);
      root_box_[d].high = std::max(root_box_[d].high, xyz[3 * i + d]);
    }
  }
  nodes_.reserve(2 * (n / kLeafSize + 1));
  Box box = root_box_;
  DivideTree(0, n, &box);
  points_.resize(3 * size_t(n));
  for (int i = 0; i < n; ++i) std::copy_n(&xyz[3 * size_t(row_[i])], 3, &points_[3 * size_t(i)]);
  input_ = nullptr;
}

int NearestPointTree::DivideTree(int left, int right, Box* box) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  const std::vector<float>& p = *input_;
  if (right - left <= kLeafSize) {
    nodes_[id].left = left;
    nodes_[id].right = right;
    for (int d = 0; d < 3; ++d) {
      (*box)[d] = {p[3 * row_[left] + d], p[3 * row_[left] + d]};
      for (int k = left + 1; k < right; ++k) {
        (*box)[d].low = std::min((*box)[d].low, p[3 * row_[k] + d]);
        (*box)[d].high = std::max((*box)[d].high, p[3 * row_[k] + d]);
      }
    }
    return id;
  }
  int idx = 0, cutfeat = 0;
  float cutval = 0.0f;
  MiddleSplit(&row_[left], right - left, &idx, &cutfeat, &cutval, *box);
  Box left_box = *box;
  left_box[cutfeat].high = cutval;
  const int child1 = DivideTree(left, left + idx, &left_box);
  Box right_box = *box;
  right_box[cutfeat].low = cutval;
  const int child2 = DivideTree(left + idx, right, &right_box);
  Node& node = nodes_[id];
  node.divfeat = cutfeat;
  node.child1 = child1;
  node.child2 = child2;
  node.divlow = left_box[cutfeat].high;
  node.divhigh = right_box[cutfeat].low;
  for (int d = 0; d < 3; ++d) {
    (*box)[d].low = std::min(left_box[d].low, right_box[d].low);
    (*box)[d].high = std::max(left_box[d].high, right_box[d].high);
  }
  return id;
}

void NearestPointTree::ComputeMinMax(const int* ind, int count, int dim, float* min_elem, float* max_elem) const {
  const std::vector<float>& p = *input_;
  *min_elem = *max_elem = p[3 * ind[0] + dim];
  for (int i = 1; i < count; ++i) {
    const float v = p[3 * ind[i] + dim];
    if (v < *min_elem) *min_elem = v;
    if (v > *max_elem) *max_elem = v;
  }
}

void NearestPointTree::MiddleSplit(int* ind, int count, int* index, int* cutfeat, float* cutval,
                                   const Box& box) const {
  // The largest span of the (approximate) box, then the exact span along it and along any axis whose
  // box span is larger.
  float max_span = box[0].high - box[0].low;
  *cutfeat = 0;
  for (int d = 1; d < 3; ++d) {
    const float span = box[d].high - box[d].low;
    if (span > max_span) {
      max_span = span;
      *cutfeat = d;
    }
  }
  float min_elem = 0.0f, max_elem = 0.0f;
  ComputeMinMax(ind, count, *cutfeat, &min_elem, &max_elem);
  *cutval = (min_elem + max_elem) / 2;
  max_span = max_elem - min_elem;
  const int k = *cutfeat;
  for (int d = 0; d < 3; ++d) {
    if (d == k) continue;
    float span = box[d].high - box[d].low;
    if (span > max_span) {
      ComputeMinMax(ind, count, d, &min_elem, &max_elem);
      span = max_elem - min_elem;
      if (span > max_span) {
        max_span = span;
        *cutfeat = d;
        *cutval = (min_elem + max_elem) / 2;
      }
    }
  }
  int lim1 = 0, lim2 = 0;
  PlaneSplit(ind, count, *cutfeat, *cutval, &lim1, &lim2);
  *index = lim1 > count / 2 ? lim1 : lim2 < count / 2 ? lim2 : count / 2;
}

void NearestPointTree::PlaneSplit(int* ind, int count, int cutfeat, float cutval, int* lim1, int* lim2) const {
  const std::vector<float>& p = *input_;
  auto at = [&](int i) { return p[3 * ind[i] + cutfeat]; };
  int left = 0, right = count - 1;
  for (;;) {
    while (left <= right && at(left) < cutval) ++left;
    while (left <= right && at(right) >= cutval) --right;
    if (left > right) break;
    std::swap(ind[left], ind[right]);
    ++left;
    --right;
  }
  *lim1 = left;
  right = count - 1;
  for (;;) {
    while (left <= right && at(left) <= cutval) ++left;
    while (left <= right && at(right) > cutval) --right;
    if (left > right) break;
    std::swap(ind[left], ind[right]);
    ++left;
    --right;
  }
  *lim2 = left;
}

NearestPointTree::Split NearestPointTree::SplitOf(const Node& node, const float q[3]) {
  const float val = q[node.divfeat];
  const float diff1 = val - node.divlow;
  const float diff2 = val - node.divhigh;
  const bool first_is_child1 = (diff1 + diff2) < 0;
  const float cut = first_is_child1 ? val - node.divhigh : val - node.divlow;
  return {first_is_child1 ? node.child1 : node.child2, first_is_child1 ? node.child2 : node.child1, cut * cut};
}

void NearestPointTree::SearchLevel(int id, const float q[3], float mindistsq, float dists[3], float* best,
                                   int* best_index) const {
  const Node& node = nodes_[id];
  if (node.child1 < 0) {
    const float worst = *best;  // FLANN reads the bound once per leaf; the result set keeps the first minimum
    for (int i = node.left; i < node.right; ++i) {
      const float dist = SquaredDistance(q, &points_[3 * size_t(i)]);
      if (dist < worst && dist < *best) {
        *best = dist;
        *best_index = i;
      }
    }
    return;
  }
  const Split split = SplitOf(node, q);
  SearchLevel(split.first, q, mindistsq, dists, best, best_index);
  const float dst = dists[node.divfeat];
  mindistsq = mindistsq + split.cut_dist - dst;
  dists[node.divfeat] = split.cut_dist;
  if (mindistsq <= *best) SearchLevel(split.second, q, mindistsq, dists, best, best_index);
  dists[node.divfeat] = dst;
}

bool NearestPointTree::Nearest(const float query[3], int* row, float* squared_distance) const {
  // KNNSimpleResultSet's initial worst distance.
  return NearestBelow(query, std::numeric_limits<float>::max(), row, squared_distance);
}

bool NearestPointTree::NearestBelow(const float query[3], float bound_squared, int* row, float* squared_distance) const {
  if (row_.empty()) return false;
  float dists[3] = {0.0f, 0.0f, 0.0f};
  const float distsq = InitialDistances(query, dists);
  float best = bound_squared;
  int index = -1;
  SearchLevel(0, query, distsq, dists, &best, &index);
  if (index < 0) return false;
  *row = row_[index];
  *squared_distance = best;
  return true;
}

float NearestPointTree::InitialDistances(const float query[3], float dists[3]) const {
  float distsq = 0.0f;
  for (int d = 0; d < 3; ++d) {
    if (query[d] < root_box_[d].low) {
      const float c = query[d] - root_box_[d].low;
      dists[d] = c * c;
      distsq += dists[d];
    }
    if (query[d] > root_box_[d].high) {
      const float c = query[d] - root_box_[d].high;
      dists[d] = c * c;
      distsq += dists[d];
    }
  }
  return distsq;
}

void NearestPointTree::SearchLevelTwo(int id, const float q[3], float mindistsq, float dists[3], float* best,
                                      int* best_index, float* second) const {
  const Node& node = nodes_[id];
  if (node.child1 < 0) {
    for (int i = node.left; i < node.right; ++i) {
      const float dist = SquaredDistance(q, &points_[3 * size_t(i)]);
      if (dist < *best) {  // the first point at the smallest distance stays, as in SearchLevel
        *second = *best;
        *best = dist;
        *best_index = i;
      } else if (dist < *second) {
        *second = dist;
      }
    }
    return;
  }
  const Split split = SplitOf(node, q);
  SearchLevelTwo(split.first, q, mindistsq, dists, best, best_index, second);
  const float dst = dists[node.divfeat];
  mindistsq = mindistsq + split.cut_dist - dst;
  dists[node.divfeat] = split.cut_dist;
  if (mindistsq <= *second) SearchLevelTwo(split.second, q, mindistsq, dists, best, best_index, second);
  dists[node.divfeat] = dst;
}

bool NearestPointTree::NearestTwoBelow(const float query[3], float bound_squared, int* row, float* squared_distance,
                                       float* other_squared) const {
  if (row_.empty()) return false;
  float dists[3] = {0.0f, 0.0f, 0.0f};
  const float distsq = InitialDistances(query, dists);
  float best = bound_squared, second = bound_squared;
  int index = -1;
  SearchLevelTwo(0, query, distsq, dists, &best, &index, &second);
  if (index < 0) return false;
  *row = row_[index];
  *squared_distance = best;
  *other_squared = second;
  return true;
}

}  // namespace perceptbench
