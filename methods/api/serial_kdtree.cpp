// SerialKdTree (serial_kdtree.h): FLANN's KDTreeSingleIndex searched through findNeighbors, which has
// no OpenMP region (flann::NNIndex::knnSearch / radiusSearch, used by pcl::KdTreeFLANN, open one per
// call); single nearest neighbours from NearestPointTree (nearest_point_tree.h), FLANN's tree and answers
// without its per-query allocation.
#include "methods/api/serial_kdtree.h"

#include "methods/api/nearest_point_tree.h"

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/matrix.h>
#include <flann/util/result_set.h>

#include <cmath>
#include <limits>

namespace perceptbench {

using FlannTree = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;

template <typename PointT>
struct SerialKdTree<PointT>::Index {
  std::vector<float> xyz;       // row-major n x 3 (FLANN reorders a copy; kept for its lifetime anyway)
  std::vector<int> cloud_index;  // row -> index into the input cloud
  std::unique_ptr<FlannTree> tree;
  std::unique_ptr<NearestPointTree> nearest;  // single nearest neighbours (k = 1, Nearest*)
  flann::SearchParams params;  // exact (eps 0), unlimited checks, as pcl::KdTreeFLANN
};

template <typename PointT>
SerialKdTree<PointT>::SerialKdTree(bool sorted) : Base(sorted) {}

template <typename PointT>
SerialKdTree<PointT>::~SerialKdTree() = default;

template <typename PointT>
void SerialKdTree<PointT>::setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices) {
  this->input_ = cloud;
  this->indices_ = indices;
  auto index = std::make_shared<Index>();
  index->params = flann::SearchParams(-1, 0.0f, this->sorted_results_);
  if (cloud != nullptr) {
    auto add = [&](int i) {
      const PointT& p = (*cloud)[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
      index->xyz.insert(index->xyz.end(), {p.x, p.y, p.z});
      index->cloud_index.push_back(i);
    };
    if (indices != nullptr) {
      for (int i : *indices) add(i);
    } else {
      for (int i = 0; i < static_cast<int>(cloud->size()); ++i) add(i);
    }
  }
  if (!index->cloud_index.empty()) {
    index->tree = std::make_unique<FlannTree>(
        flann::Matrix<float>(index->xyz.data(), index->cloud_index.size(), 3),
        flann::KDTreeSingleIndexParams(15));  // pcl::KdTreeFLANN's 15 points per leaf
    index->tree->buildIndex();
    index->nearest = std::make_unique<NearestPointTree>(index->xyz);
  }
  index_ = std::move(index);
}

template <typename PointT>
size_t SerialKdTree<PointT>::size() const {
  return index_ == nullptr ? 0 : index_->cloud_index.size();
}

template <typename PointT>
int SerialKdTree<PointT>::nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                                         std::vector<float>& k_sqr_distances) const {
  k_indices.clear();
  k_sqr_distances.clear();
  if (index_ == nullptr || index_->tree == nullptr || k <= 0) return 0;
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z)) return 0;
  const float q[3] = {point.x, point.y, point.z};
  if (k == 1) {  // ICP's correspondence search
    int row = 0;
    float sq = 0.0f;
    index_->nearest->Nearest(q, &row, &sq);
    k_indices.assign(1, index_->cloud_index[row]);
    k_sqr_distances.assign(1, sq);
    return 1;
  }
  const size_t n = std::min(static_cast<size_t>(k), index_->cloud_index.size());
  flann::KNNResultSet<float> result(static_cast<int>(n));
  index_->tree->findNeighbors(result, q, index_->params);
  std::vector<size_t> rows(n);
  k_sqr_distances.resize(n);
  result.copy(rows.data(), k_sqr_distances.data(), n, /*sorted=*/true);
  k_indices.resize(n);
  for (size_t i = 0; i < n; ++i) k_indices[i] = index_->cloud_index[rows[i]];
  return static_cast<int>(n);
}

template <typename PointT>
int SerialKdTree<PointT>::radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices,
                                       std::vector<float>& k_sqr_distances, unsigned int max_nn) const {
  k_indices.clear();
  k_sqr_distances.clear();
  if (index_ == nullptr || index_->tree == nullptr) return 0;
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z)) return 0;
  const float q[3] = {point.x, point.y, point.z};
  const float radius_sq = static_cast<float>(radius * radius);  // L2_Simple distances are squared
  const bool sorted = this->sorted_results_;
  std::vector<size_t> rows;
  auto take = [&](auto& result) {
    index_->tree->findNeighbors(result, q, index_->params);
    const size_t n = result.size();
    rows.resize(n);
    k_sqr_distances.resize(n);
    if (n > 0) result.copy(rows.data(), k_sqr_distances.data(), n, sorted);
  };
  if (max_nn > 0 && max_nn < index_->cloud_index.size()) {
    flann::KNNRadiusResultSet<float> result(radius_sq, max_nn);
    take(result);
  } else {
    flann::RadiusResultSet<float> result(radius_sq);
    take(result);
  }
  k_indices.resize(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) k_indices[i] = index_->cloud_index[rows[i]];
  return static_cast<int>(rows.size());
}

template <typename PointT>
float SerialKdTree<PointT>::NearestSquaredDistance(const Eigen::Vector3f& query) const {
  if (index_ == nullptr || index_->tree == nullptr || !query.allFinite()) return std::numeric_limits<float>::infinity();
  int row = 0;
  float sq = 0.0f;
  index_->nearest->Nearest(query.data(), &row, &sq);
  return sq;
}

template <typename PointT>
bool SerialKdTree<PointT>::Nearest(const Eigen::Vector3f& query, int* index, float* squared_distance) const {
  if (index_ == nullptr || index_->tree == nullptr || !query.allFinite()) return false;
  int row = 0;
  if (!index_->nearest->Nearest(query.data(), &row, squared_distance)) return false;
  *index = index_->cloud_index[row];
  return true;
}

template class SerialKdTree<pcl::PointXYZ>;
template class SerialKdTree<pcl::PointNormal>;

}  // namespace perceptbench
