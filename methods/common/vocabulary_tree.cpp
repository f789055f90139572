#include "methods/common/vocabulary_tree.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"
#include "methods/common/vocabulary_kmeans.h"

namespace perceptbench {
namespace {

vocabulary::RowView ViewOf(const cv::Mat& descriptors, VocabularyTree::DescriptorKind kind) {
  vocabulary::RowView view;
  view.data = descriptors.data;
  view.stride_bytes = descriptors.step[0];
  view.columns = descriptors.cols;
  view.binary = kind == VocabularyTree::DescriptorKind::kBinary;
  view.bytes_l2 = kind == VocabularyTree::DescriptorKind::kByteL2;
  return view;
}

// Seed of the clustering at a node: the caller's seed and the node's index (nodes are numbered in the
// same order on every run).
uint64_t NodeSeed(uint64_t seed, int node) { return SplitMix64(seed ^ SplitMix64(static_cast<uint64_t>(node) + 1)); }

}  // namespace

Status VocabularyTreeParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireAtLeast("branching", branching, 2));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("depth", depth, 1));
  if (std::pow(static_cast<double>(branching), depth) > 2147483647.0) {
    return params::FieldError("depth", "branching^depth must be <= 2^31 - 1 (got " + std::to_string(branching) +
                                           "^" + std::to_string(depth) + ")");
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("kmeans_iterations", kmeans_iterations, 1));
  PB_RETURN_IF_ERROR(params::RequireInRange("scoring_levels", scoring_levels, 1, depth));
  return Status::Ok();
}

Result<VocabularyTree> VocabularyTree::Train(const cv::Mat& descriptors, const VocabularyTreeParams& params,
                                             uint64_t seed) {
  return Train(descriptors, params, seed,
               descriptors.type() == CV_8UC1 ? DescriptorKind::kBinary : DescriptorKind::kFloat);
}

Result<VocabularyTree> VocabularyTree::Train(const cv::Mat& descriptors, const VocabularyTreeParams& params,
                                             uint64_t seed, DescriptorKind kind) {
  PB_RETURN_IF_ERROR(params.Validate());
  if (descriptors.rows < 1) return InvalidInput("VocabularyTree::Train: no training descriptors");
  VocabularyTree tree;
  tree.params_ = params;
  tree.kind_ = kind;
  tree.columns_ = descriptors.cols;
  PB_RETURN_IF_ERROR(tree.CheckRows(descriptors, "VocabularyTree::Train"));
  tree.nodes_.push_back(Node{});
  if (tree.kind_ != DescriptorKind::kBinary) {
    tree.float_centres_.assign(static_cast<size_t>(tree.columns_), 0.0f);
  } else {
    tree.binary_centres_.assign(static_cast<size_t>(tree.columns_), 0);
  }
  std::vector<int> indices(static_cast<size_t>(descriptors.rows));
  std::iota(indices.begin(), indices.end(), 0);
  tree.SplitNode(descriptors, 0, indices.data(), descriptors.rows, seed);
  tree.NumberNodes();
  tree.UpdateWeights();
  return tree;
}

void VocabularyTree::SplitNode(const cv::Mat& descriptors, int node, int* indices, int count, uint64_t seed) {
  if (nodes_[node].depth >= params_.depth || count < 2) return;
  const vocabulary::RowView rows = ViewOf(descriptors, kind_);
  Rng rng(NodeSeed(seed, node));
  vocabulary::Clusters clusters =
      vocabulary::ClusterRows(rows, indices, count, params_.branching, params_.kmeans_iterations, rng);
  if (clusters.num_clusters < 2) return;  // all rows equal: a leaf
  // Children are consecutive nodes; their rows are regrouped by cluster (a counting sort, stable).
  const int first_child = static_cast<int>(nodes_.size());
  nodes_[node].first_child = first_child;
  nodes_[node].num_children = clusters.num_clusters;
  for (int c = 0; c < clusters.num_clusters; ++c) {
    Node child;
    child.depth = nodes_[node].depth + 1;
    nodes_.push_back(child);
  }
  if (kind_ != DescriptorKind::kBinary) {
    float_centres_.insert(float_centres_.end(), clusters.float_centres.begin(), clusters.float_centres.end());
  } else {
    binary_centres_.insert(binary_centres_.end(), clusters.binary_centres.begin(), clusters.binary_centres.end());
  }
  std::vector<int> starts(static_cast<size_t>(clusters.num_clusters) + 1, 0);
  for (int i = 0; i < count; ++i) ++starts[clusters.assignment[i] + 1];
  std::partial_sum(starts.begin(), starts.end(), starts.begin());
  std::vector<int> grouped(static_cast<size_t>(count));
  std::vector<int> fill(starts.begin(), starts.end() - 1);
  for (int i = 0; i < count; ++i) grouped[fill[clusters.assignment[i]]++] = indices[i];
  std::copy(grouped.begin(), grouped.end(), indices);
  clusters = vocabulary::Clusters{};
  grouped = std::vector<int>{};
  for (int c = 0; c < nodes_[node].num_children; ++c) {
    SplitNode(descriptors, first_child + c, indices + starts[c], starts[c + 1] - starts[c], seed);
  }
}

void VocabularyTree::NumberNodes() {
  num_leaves_ = 0;
  num_words_ = 0;
  const int first_scored_depth = params_.depth - params_.scoring_levels + 1;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    Node& node = nodes_[i];
    const bool is_leaf = node.num_children == 0;
    node.leaf = is_leaf ? num_leaves_++ : -1;
    node.word = (i != 0 && (is_leaf || node.depth >= first_scored_depth)) ? num_words_++ : -1;
  }
  // A tree that is a single root (all training rows equal) has one leaf; it is also its one word.
  if (num_words_ == 0) nodes_[0].word = num_words_++;
  inverted_.assign(static_cast<size_t>(num_words_), {});
  for (size_t image = 0; image < image_words_.size(); ++image) {
    for (const auto& [word, count] : image_words_[image]) {
      inverted_[word].push_back(Posting{static_cast<int32_t>(image), count});
    }
  }
}

Status VocabularyTree::CheckRows(const cv::Mat& descriptors, const char* what) const {
  const int want_type = kind_ == DescriptorKind::kFloat ? CV_32FC1 : CV_8UC1;
  const char* element = kind_ == DescriptorKind::kFloat ? " float" : kind_ == DescriptorKind::kBinary ? " byte" : " 8-bit L2";
  if (descriptors.empty() && descriptors.rows == 0) return Status::Ok();
  if (descriptors.dims != 2 || (descriptors.type() != CV_32FC1 && descriptors.type() != CV_8UC1)) {
    return InvalidInput(std::string(what) + ": descriptors must be a 2-D CV_32FC1 or CV_8UC1 matrix (got type " +
                        std::to_string(descriptors.type()) + ")");
  }
  if (descriptors.type() != want_type || descriptors.cols != columns_) {
    return InvalidInput(std::string(what) + ": the tree holds " + std::to_string(columns_) +
                        element + " columns, the descriptors are " +
                        std::to_string(descriptors.cols) + (descriptors.type() == CV_32FC1 ? " float" : " byte") +
                        " columns");
  }
  if (columns_ < 1) return InvalidInput(std::string(what) + ": descriptors have no columns");
  if (kind_ == DescriptorKind::kFloat && !cv::checkRange(descriptors)) {
    return InvalidInput(std::string(what) + ": descriptors hold a NaN or infinite value");
  }
  return Status::Ok();
}

int VocabularyTree::Descend(const cv::Mat& descriptors, int row, std::vector<int>* path_words) const {
  const size_t n = static_cast<size_t>(columns_);
  // The child whose centre is nearest (the first of equals); `distance` is L2^2 or Hamming.
  const auto nearest = [&](const auto* d, const auto* centres, auto distance, int first, int count) {
    int best = first;
    auto best_d = distance(d, centres + first * n, columns_);
    for (int c = first + 1; c < first + count; ++c) {
      const auto dist = distance(d, centres + c * n, columns_);
      if (dist < best_d) {
        best_d = dist;
        best = c;
      }
    }
    return best;
  };
  // An 8-bit L2 row is converted to floats once and descends as a float row (on the stack for rows
  // of up to 256 values, SIFT's 128 among them).
  float on_stack[256];
  std::vector<float> on_heap;
  const float* float_row = kind_ == DescriptorKind::kFloat ? descriptors.ptr<float>(row) : nullptr;
  if (kind_ == DescriptorKind::kByteL2) {
    float* converted = columns_ <= 256 ? on_stack : (on_heap.resize(n), on_heap.data());
    const uint8_t* bytes = descriptors.ptr<uint8_t>(row);
    for (int j = 0; j < columns_; ++j) converted[j] = bytes[j];
    float_row = converted;
  }
  int node = 0;
  while (nodes_[node].num_children > 0) {
    const Node& at = nodes_[node];
    node = float_row != nullptr
               ? nearest(float_row, float_centres_.data(), vocabulary::SquaredL2, at.first_child, at.num_children)
               : nearest(descriptors.ptr<uint8_t>(row), binary_centres_.data(), vocabulary::Hamming, at.first_child,
                         at.num_children);
    if (path_words != nullptr && nodes_[node].word >= 0) path_words->push_back(nodes_[node].word);
  }
  if (path_words != nullptr && node == 0) path_words->push_back(nodes_[0].word);
  return node;
}

std::vector<std::pair<int32_t, float>> VocabularyTree::WordCounts(const cv::Mat& descriptors) const {
  std::vector<int> words;
  words.reserve(static_cast<size_t>(descriptors.rows) * static_cast<size_t>(params_.scoring_levels));
  for (int r = 0; r < descriptors.rows; ++r) Descend(descriptors, r, &words);
  std::sort(words.begin(), words.end());
  std::vector<std::pair<int32_t, float>> counts;
  for (size_t i = 0; i < words.size();) {
    size_t j = i;
    while (j < words.size() && words[j] == words[i]) ++j;
    counts.emplace_back(words[i], static_cast<float>(j - i));
    i = j;
  }
  return counts;
}

Result<std::vector<int>> VocabularyTree::QuantizeToLeaves(const cv::Mat& descriptors) const {
  PB_RETURN_IF_ERROR(CheckRows(descriptors, "VocabularyTree::QuantizeToLeaves"));
  std::vector<int> leaves(static_cast<size_t>(descriptors.rows));
  for (int r = 0; r < descriptors.rows; ++r) leaves[r] = nodes_[Descend(descriptors, r, nullptr)].leaf;
  return leaves;
}

Result<int> VocabularyTree::AddImages(const std::vector<cv::Mat>& images) {
  for (size_t i = 0; i < images.size(); ++i) {
    PB_RETURN_IF_ERROR(CheckRows(images[i], "VocabularyTree::AddImages").WithContext("image " + std::to_string(i)));
  }
  const int first = num_images();
  for (const cv::Mat& image : images) {
    const int32_t index = static_cast<int32_t>(image_words_.size());
    image_words_.push_back(WordCounts(image));
    for (const auto& [word, count] : image_words_.back()) inverted_[word].push_back(Posting{index, count});
  }
  UpdateWeights();
  return first;
}

void VocabularyTree::ClearDatabase() {
  image_words_.clear();
  for (auto& postings : inverted_) postings.clear();
  UpdateWeights();
}

void VocabularyTree::UpdateWeights() {
  const double n = static_cast<double>(image_words_.size());
  weights_.assign(static_cast<size_t>(num_words_), 1.0);
  if (params_.weighting == VocabularyWeighting::kTfIdf) {
    for (int w = 0; w < num_words_; ++w) {
      const double n_w = static_cast<double>(inverted_[w].size());
      weights_[w] = n_w > 0 ? std::log(n / n_w) : 0.0;
    }
  }
  db_weights_ = params_.idf_on_db_vectors ? weights_ : std::vector<double>(weights_.size(), 1.0);
  image_norms_.assign(image_words_.size(), 0.0);
  for (size_t image = 0; image < image_words_.size(); ++image) {
    double norm = 0.0;
    for (const auto& [word, count] : image_words_[image]) {
      const double v = db_weights_[word] * count;
      norm += params_.norm == VocabularyNorm::kL1 ? std::abs(v) : v * v;
    }
    image_norms_[image] = params_.norm == VocabularyNorm::kL1 ? norm : std::sqrt(norm);
  }
}

Result<std::vector<VocabularyMatch>> VocabularyTree::Query(const cv::Mat& descriptors, size_t max_results) const {
  PB_RETURN_IF_ERROR(CheckRows(descriptors, "VocabularyTree::Query"));
  return Find(WordCounts(descriptors), max_results);
}

Result<VocabularyTree::WordHistogram> VocabularyTree::QuantizeToWords(const cv::Mat& descriptors) const {
  PB_RETURN_IF_ERROR(CheckRows(descriptors, "VocabularyTree::QuantizeToWords"));
  return WordCounts(descriptors);
}

std::vector<VocabularyMatch> VocabularyTree::Find(const WordHistogram& counts, size_t max_results) const {
  const bool l1 = params_.norm == VocabularyNorm::kL1;
  double q_norm = 0.0;
  for (const auto& [word, count] : counts) {
    const double v = weights_[word] * count;
    q_norm += l1 ? std::abs(v) : v * v;
  }
  if (!l1) q_norm = std::sqrt(q_norm);
  // Sec. 4, Eq. 5 over the words query and image share: L1 sums |q_i - d_i| - |q_i| - |d_i|, L2 sums
  // q_i d_i (||q - d||_2^2 = 2 - 2 q.d); all weights are >= 0.
  std::vector<double> shared(image_words_.size(), 0.0);
  if (q_norm > 0.0) {
    for (const auto& [word, count] : counts) {
      const double q = weights_[word] * count / q_norm;
      if (q == 0.0) continue;
      const double w_db = db_weights_[word];
      for (const Posting& posting : inverted_[word]) {
        const double d = w_db * posting.count / image_norms_[posting.image];
        shared[posting.image] += l1 ? std::abs(q - d) - q - d : q * d;
      }
    }
  }
  const double worst = l1 ? 2.0 : std::sqrt(2.0);
  std::vector<VocabularyMatch> matches(image_words_.size());
  for (size_t image = 0; image < image_words_.size(); ++image) {
    double score = worst;
    if (q_norm > 0.0 && image_norms_[image] > 0.0) {
      score = l1 ? std::max(0.0, 2.0 + shared[image]) : std::sqrt(std::max(0.0, 2.0 - 2.0 * shared[image]));
    }
    matches[image] = VocabularyMatch{static_cast<int>(image), std::min(score, worst)};
  }
  const size_t keep = max_results == 0 ? matches.size() : std::min(max_results, matches.size());
  const auto better = [](const VocabularyMatch& a, const VocabularyMatch& b) {
    return a.score < b.score || (a.score == b.score && a.image < b.image);
  };
  std::partial_sort(matches.begin(), matches.begin() + static_cast<std::ptrdiff_t>(keep), matches.end(), better);
  matches.resize(keep);
  return matches;
}

}  // namespace perceptbench
