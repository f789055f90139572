// A drop-in pcl::search::KdTree whose single-point searches skip PCL's OpenMP wrapper.
// Single nearest neighbours (k = 1, Nearest, NearestSquaredDistance) use NearestPointTree, the same
// tree and answers at about twice the speed (nearest_point_tree.h).
//
// Why: PCL 1.13's KdTreeFLANN answers every single-point nearestKSearch / radiusSearch through
// flann::Index::knnSearch / radiusSearch, which opens `#pragma omp parallel num_threads(1)` per
// query. This libgomp ends every parallel region with a futex wake system call, even for a team of
// one (measured: 2.7 M futex calls in a 14 s p01 benchmark run; with KdTreeFLANN ~60-70% of a recognition's
// CPU time is kernel + libgomp, see methods/p01_cvfh/README.md "Speed"). SerialKdTree builds the same FLANN
// index (KDTreeSingleIndex, 15 points per leaf, exact search, eps = 0, x/y/z only, non-finite points
// skipped, as KdTreeFLANN does) and calls its findNeighbors directly: same neighbours, no parallel
// region, no system call.
//
// Usable wherever PCL takes a pcl::search::KdTree<PointT>::Ptr or pcl::search::Search<PointT>::Ptr
// (ICP's setSearchMethodTarget, NormalEstimation::setSearchMethod, region growing). Thread-safe for
// concurrent const searches after setInputCloud. Instantiated for pcl::PointXYZ and pcl::PointNormal
// (serial_kdtree.cpp).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <memory>
#include <vector>

namespace perceptbench {

template <typename PointT>
class SerialKdTree : public pcl::search::KdTree<PointT> {
 public:
  using Base = pcl::search::KdTree<PointT>;
  using typename Base::PointCloudConstPtr;
  using Ptr = std::shared_ptr<SerialKdTree<PointT>>;
  using ConstPtr = std::shared_ptr<const SerialKdTree<PointT>>;
  using pcl::search::Search<PointT>::nearestKSearch;
  using pcl::search::Search<PointT>::radiusSearch;

  /// sorted: radius-search results sorted by distance (k-NN results always are), as pcl's KdTree.
  explicit SerialKdTree(bool sorted = true);
  ~SerialKdTree() override;

  /// Builds the index over the finite points of `cloud` (or of `indices` into it). Returned indices
  /// refer to `cloud`.
  void setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices = pcl::IndicesConstPtr()) override;

  /// The k nearest (squared distances), nearest first. Returns the count (0 for an empty index or a
  /// non-finite query).
  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override;

  /// Neighbours within `radius` metres (squared distances); at most max_nn when max_nn > 0 (then the
  /// max_nn nearest). Sorted by distance when the tree is sorted.
  int radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances,
                   unsigned int max_nn = 0) const override;

  /// Squared distance to the nearest indexed point, or +inf for an empty index (the hot path of ICP
  /// scoring: no vectors).
  float NearestSquaredDistance(const Eigen::Vector3f& query) const;

  /// The nearest indexed point: its index into the input cloud and squared distance (m^2). False for an
  /// empty index or a non-finite query. The same neighbour as nearestKSearch with k = 1 and as
  /// pcl::KdTreeFLANN (FLANN keeps the first point found at the smallest distance), without vectors.
  bool Nearest(const Eigen::Vector3f& query, int* index, float* squared_distance) const;

  /// Number of indexed points.
  size_t size() const;

 private:
  struct Index;
  std::shared_ptr<const Index> index_;
};

extern template class SerialKdTree<pcl::PointXYZ>;
extern template class SerialKdTree<pcl::PointNormal>;

}  // namespace perceptbench
