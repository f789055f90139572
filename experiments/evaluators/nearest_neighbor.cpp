#include "experiments/evaluators/nearest_neighbor.h"

#include <nanoflann.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench::evaluators {
namespace {

/// nanoflann's dataset adaptor over the copied points.
struct PointSet {
  std::vector<Eigen::Vector3d> points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<Eigen::Index>(dim)]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const {
    return false;  // nanoflann computes the bounding box itself
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointSet>, PointSet, 3,
                                                   uint32_t>;

// Points per leaf: nanoflann's default (10); the search is exact for any value.
constexpr size_t kLeafMaxSize = 10;

}  // namespace

struct NearestNeighborIndex::Tree {
  explicit Tree(const std::vector<Eigen::Vector3d>& p)
      : set{p}, index(3, set, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafMaxSize)) {}
  PointSet set;
  KdTree index;  // refers to `set`: built after it (member order)
};

NearestNeighborIndex::NearestNeighborIndex(const std::vector<Eigen::Vector3d>& points) {
  for (const Eigen::Vector3d& p : points) PB_CHECK(p.allFinite()) << "NearestNeighborIndex: non-finite point";
  PB_CHECK(points.size() < std::numeric_limits<uint32_t>::max()) << "NearestNeighborIndex: too many points";
  if (!points.empty()) tree_ = std::make_unique<Tree>(points);
}

NearestNeighborIndex::~NearestNeighborIndex() = default;
NearestNeighborIndex::NearestNeighborIndex(NearestNeighborIndex&&) noexcept = default;
NearestNeighborIndex& NearestNeighborIndex::operator=(NearestNeighborIndex&&) noexcept = default;

size_t NearestNeighborIndex::size() const { return tree_ == nullptr ? 0 : tree_->set.points.size(); }

int NearestNeighborIndex::Nearest(const Eigen::Vector3d& query, double* distance) const {
  if (tree_ == nullptr || !query.allFinite()) {
    if (distance) {
      *distance = tree_ == nullptr ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
    }
    return -1;
  }
  uint32_t index = 0;
  double d_sq = 0.0;
  nanoflann::KNNResultSet<double, uint32_t> result(1);
  result.init(&index, &d_sq);
  tree_->index.findNeighbors(result, query.data(), nanoflann::SearchParams());
  // The distance from the points themselves (Eigen's norm), not nanoflann's accumulated square.
  if (distance) *distance = (tree_->set.points[index] - query).norm();
  return static_cast<int>(index);
}

double NearestNeighborIndex::NearestDistance(const Eigen::Vector3d& query) const {
  double d = 0.0;
  Nearest(query, &d);
  return d;
}

}  // namespace perceptbench::evaluators
