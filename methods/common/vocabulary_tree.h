// Vocabulary tree (Nister and Stewenius, "Scalable Recognition with a Vocabulary Tree", CVPR 2006), the
// one image-retrieval index of p07 (ODUfinder) and p11 (semantic place recognition):
//  - hierarchical k-means with branching factor k and depth L (Sec. 3) over the rows of an OpenCV
//    descriptor matrix: CV_32F rows by k-means (L2, k-means++ seeding), CV_8U rows (ORB, BRISK, AKAZE's
//    MLDB) by k-majority (Hamming; Grana et al. 2013: each centre bit is the majority of its members');
//  - a descriptor's path ends at a leaf; the words are the leaves and, with scoring_levels > 1, the
//    inner nodes of the lowest scoring_levels levels (Sec. 4's hierarchical scoring, where every node is
//    a word);
//  - entropy (IDF) weights w_i = ln(N / N_i) (Sec. 4, Eq. 4), N database images, N_i of them with a
//    descriptor through word i; a word no database image has gets w_i = 0 (it cannot rank them);
//  - the score of query q against database image d (Sec. 4, Eq. 3) is the distance
//    s(q, d) = || q / |q| - d / |d| || in the L1 or L2 norm (0 = identical, L1 <= 2, L2 <= sqrt(2)),
//    with q_i = w_i x (count of word i in q) (Eq. 1-2), computed from inverted files over the words both
//    have (Sec. 4, Eq. 5: ||q - d||_p^p = 2 + sum_{i: q_i != 0, d_i != 0} (|q_i - d_i|^p - |q_i|^p - |d_i|^p)
//    for unit vectors);
//  - database images are added incrementally (weights and norms are recomputed after each AddImages);
//  - with idf_on_db_vectors = false the database vectors keep w_i = 1 (d_i = count; ODUfinder's
//    reference code) while the query is weighted, d's norm is taken over those unweighted counts;
//  - Save / Load: a versioned binary file (magic "PBVOCTRE", version 2).
// Deterministic for a seed: every random draw comes from an Rng seeded by the caller's seed (experiment
// seed + stable trial id, datasets/core/rng.h StreamSeed) and the node's position in the tree.
// OpenCV stays in the .cpp files: cv::Mat is forward-declared.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace cv {
class Mat;
}  // namespace cv

namespace perceptbench {

/// The norm of the score (Sec. 4, Eq. 3; the paper reports better retrieval with L1 than with L2).
enum class VocabularyNorm { kL1, kL2 };
inline std::array<std::pair<VocabularyNorm, const char*>, 2> EnumNames(VocabularyNorm) {
  return {{{VocabularyNorm::kL1, "l1"}, {VocabularyNorm::kL2, "l2"}}};
}

/// The weight of a word (Sec. 4): entropy weighting (TF-IDF) or w_i = 1 for every word (term
/// frequency only, as p11's suggested default).
enum class VocabularyWeighting { kTfIdf, kTf };
inline std::array<std::pair<VocabularyWeighting, const char*>, 2> EnumNames(VocabularyWeighting) {
  return {{{VocabularyWeighting::kTfIdf, "tf_idf"}, {VocabularyWeighting::kTf, "tf"}}};
}

struct VocabularyTreeParams {
  int branching = 10;  // k, children per node; >= 2 (Nister and Stewenius 2006's experiments: k = 10)
  int depth = 6;       // L, levels below the root; >= 1, k^L <= 2^31 - 1 (their experiments: L = 6, 10^6 leaves)
  // Lloyd / k-majority iterations per node; >= 1. The paper gives none; 10 is a choice that bounds the
  // training cost at ~10 passes over the rows per level (a node stops earlier when no assignment
  // changes), not a tuned value.
  int kmeans_iterations = 10;
  // Levels of words, counted from the bottom (1 = leaves only, as ODUfinder; depth = every node below
  // the root, as the paper's hierarchical scoring); in [1, depth].
  int scoring_levels = 1;
  VocabularyNorm norm = VocabularyNorm::kL1;
  VocabularyWeighting weighting = VocabularyWeighting::kTfIdf;
  // With kTfIdf: whether database vectors carry the weights too (d_i = w_i x count, Sec. 4, Eq. 2), or
  // only the query does (d_i = count, i.e. w_i = 1 on database vectors), as ODUfinder's reference code
  // (issue 22, p07): the query side always has q_i = w_i x count. No effect with kTf.
  bool idf_on_db_vectors = true;

  /// Names the bad field.
  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("branching", branching);
    f("depth", depth);
    f("kmeans_iterations", kmeans_iterations);
    f("scoring_levels", scoring_levels);
    f("norm", norm);
    f("weighting", weighting);
    f("idf_on_db_vectors", idf_on_db_vectors);
  }
};

/// One database image's score against a query: `image` is the index AddImages gave it (0-based, in the
/// order added), `score` the distance s(q, d) above (lower is better).
struct VocabularyMatch {
  int image = 0;
  double score = 0.0;
};

class VocabularyTree {
 public:
  /// The element type of the rows a tree quantises: floats under L2 (CV_32F), packed bits under
  /// Hamming distance (CV_8U) or 8-bit values under L2 (CV_8U; SIFT's byte descriptors: float centres,
  /// the same tree as the float rows of the same values would give).
  enum class DescriptorKind : uint8_t { kFloat = 0, kBinary = 1, kByteL2 = 2 };

  /// Trains the tree on the rows of `descriptors` (CV_32F or CV_8U, one channel, >= 1 row, >= 1 column,
  /// finite floats). A node is split while it is above depth L and holds >= 2 distinct rows; its
  /// children are its non-empty clusters (a node with <= k rows gets one child per distinct row), so a
  /// tree on fewer than k^L distinct rows has fewer than k^L leaves. Bad params or input: InvalidInput.
  /// CV_32F rows are kFloat, CV_8U rows kBinary.
  static Result<VocabularyTree> Train(const cv::Mat& descriptors, const VocabularyTreeParams& params,
                                      uint64_t seed);
  /// The same with the rows' kind given: kByteL2 takes CV_8U rows under L2. InvalidInput when the
  /// matrix type does not fit the kind.
  static Result<VocabularyTree> Train(const cv::Mat& descriptors, const VocabularyTreeParams& params, uint64_t seed,
                                      DescriptorKind kind);
  /// Reads a file written by Save. A missing file is NotFound; a file that is not a vocabulary tree of
  /// this version, is truncated or holds inconsistent sizes is InvalidInput naming the path.
  static Result<VocabularyTree> Load(const std::string& path);
  /// Writes the params, the tree and the database (atomically). IoError naming the path on failure.
  Status Save(const std::string& path) const;

  /// The leaf word of each row (an index in [0, num_leaves())). InvalidInput when the rows' type or
  /// width differ from the training rows'.
  Result<std::vector<int>> QuantizeToLeaves(const cv::Mat& descriptors) const;

  /// Adds database images (each a descriptor matrix as in QuantizeToLeaves; 0 rows is an image without
  /// words) and recomputes the weights and norms; returns the index of the first one added.
  Result<int> AddImages(const std::vector<cv::Mat>& images);
  /// Removes every database image (the tree stays).
  void ClearDatabase();

  /// The database images sorted by score (ascending; ties by image index), at most max_results of them
  /// (0 = all). Images sharing no word with the query score the maximum (2 in L1, sqrt(2) in L2).
  /// Const and free of shared scratch state: threads may query one tree at once (not during AddImages).
  /// The same as Find(QuantizeToWords(descriptors), max_results).
  Result<std::vector<VocabularyMatch>> Query(const cv::Mat& descriptors, size_t max_results = 0) const;

  /// A document's words: sorted (word index, occurrences) pairs.
  using WordHistogram = std::vector<std::pair<int32_t, float>>;
  /// Query's first half, the quantisation: every row's path down the tree, its words counted.
  /// InvalidInput as QuantizeToLeaves.
  Result<WordHistogram> QuantizeToWords(const cv::Mat& descriptors) const;
  /// Query's second half, the database search over the inverted files (words from QuantizeToWords).
  std::vector<VocabularyMatch> Find(const WordHistogram& words, size_t max_results = 0) const;

  const VocabularyTreeParams& params() const { return params_; }
  DescriptorKind kind() const { return kind_; }
  int descriptor_columns() const { return columns_; }  // floats or bytes per row
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_leaves() const { return num_leaves_; }
  int num_words() const { return num_words_; }
  int num_images() const { return static_cast<int>(image_words_.size()); }
  /// The weight w_i of word i (0 before any image is added, for kTfIdf).
  double word_weight(int word) const { return weights_.at(static_cast<size_t>(word)); }

 private:
  struct Node {
    int32_t first_child = -1;  // index of the first of num_children consecutive nodes; -1 for a leaf
    int32_t num_children = 0;
    int32_t depth = 0;  // root 0
    int32_t leaf = -1;  // leaf index, -1 for an inner node
    int32_t word = -1;  // word index, -1 when the node is not a word
  };
  struct Posting {
    int32_t image = 0;
    float count = 0;  // occurrences of the word in the image
  };
  friend struct VocabularyTreeFile;  // vocabulary_tree_io.cpp

  VocabularyTree() = default;
  /// Splits node `node`, which holds the training rows indices[0, count), and its descendants.
  void SplitNode(const cv::Mat& descriptors, int node, int* indices, int count, uint64_t seed);
  Status CheckRows(const cv::Mat& descriptors, const char* what) const;
  /// The node reached from the root by row `row` of `descriptors`, and the words along its path.
  int Descend(const cv::Mat& descriptors, int row, std::vector<int>* path_words) const;
  /// Sorted (word, count) pairs of a descriptor matrix.
  std::vector<std::pair<int32_t, float>> WordCounts(const cv::Mat& descriptors) const;
  /// Assigns leaf and word indices from the node structure (after training or loading).
  void NumberNodes();
  /// Weights from the inverted files, then every image's norm.
  void UpdateWeights();

  VocabularyTreeParams params_;
  DescriptorKind kind_ = DescriptorKind::kFloat;
  int columns_ = 0;
  std::vector<Node> nodes_;              // nodes_[0] is the root; children are consecutive
  std::vector<float> float_centres_;     // kFloat, kByteL2: num_nodes x columns (the root's row unused)
  std::vector<uint8_t> binary_centres_;  // kBinary: num_nodes x columns
  int num_leaves_ = 0;
  int num_words_ = 0;
  // Database.
  std::vector<std::vector<std::pair<int32_t, float>>> image_words_;  // per image: sorted (word, count)
  std::vector<std::vector<Posting>> inverted_;                       // per word: images in index order
  std::vector<double> weights_;                                      // per word: w_i of the query side
  std::vector<double> db_weights_;                                   // per word: w_i of the database side
  std::vector<double> image_norms_;                                  // per image: |d| in the params' norm
};

}  // namespace perceptbench
