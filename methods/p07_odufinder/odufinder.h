// p07_odufinder: ODUfinder (paper p07, Sec. V; the released ROS code marked [ref-code] in
// papers/notes/p07_odufinder.md): SIFT on the grey image, a vocabulary tree with TF-IDF over the
// database images (methods/common/vocabulary_tree.h: leaf words, idf = ln(N / N_w), L1-normalised
// vectors, score s = L1 distance in [0, 2], 0 best), and the query by keypoint over-segmentation
// (over_segmentation.h):
//  - scoring fused_votes (Sec. V-C, "the power-horse idea"): every cluster of >= s_cluster keypoints
//    is one query document; each of its top votes_per_query (10) database images gets (2 - s) added to
//    its total (the reference code's update_matches_map; the paper's undefined "probabilistic
//    comparison" is this sum of (2 - L1) votes); include_full_doc adds the whole image's document as
//    one more query (the early reference code); a label's score is the best total over its images
//    (its views; the later reference code);
//  - scoring single_document: the original vocabulary-tree retrieval (Nister and Stewenius), one
//    document of all keypoints, a label's score = 2 - s of its best image (the baseline of Sec. V-C);
//  - unknown (Sec. VI): the best label score below unknown_threshold (paper 0.5; [ref-code] 0.3), or
//    no evidence at all;
//  - learning (Sec. VI): AddDocuments quantises new images with the unchanged tree and adds them to
//    the database; the tree recomputes the idf weights.
// Protocol differences: cv::SIFT (OpenCV 4.6, float descriptors) stands in for libsiftfast; a word no
// database image holds has idf 0 here (1 in [ref-code]: it only enlarges the query's norm there).
// Stages of Query: image, features (on a cache miss), clustering, quantise (every query document's
// words) and find (the database search of every query document), Table I's split of a query.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/baselines/opencv_images/feature_retriever.h"
#include "methods/baselines/opencv_images/opencv_features.h"
#include "methods/common/vocabulary_tree.h"
#include "methods/p07_odufinder/over_segmentation.h"

namespace perceptbench::p07 {

enum class OduScoring { kFusedVotes, kSingleDocument };
inline std::array<std::pair<OduScoring, const char*>, 2> EnumNames(OduScoring) {
  return {{{OduScoring::kFusedVotes, "fused_votes"}, {OduScoring::kSingleDocument, "single_document"}}};
}

/// The tree of the small (Semantic3D-like) database, Sec. V-A: K = L = 5, leaf words, L1, TF-IDF,
/// database vectors unweighted as [ref-code].
VocabularyTreeParams OduTreeDefaults();

/// cv::SIFT with its defaults and descriptorType CV_8U (ODUfinder's detector).
inline OpenCvFeatureChoice ByteSift() {
  OpenCvFeatureChoice c;
  c.sift.descriptor_type = SiftDescriptorType::kByte;
  return c;
}

struct OduFinderParams {
  // SIFT with OpenCV's (Lowe's) defaults and CV_8U descriptors (issue 22: the catalogue's 2.5 M rows
  // in 320 MB, not 1.28 GB; the same values as the floats).
  OpenCvFeatureChoice detector = ByteSift();
  VocabularyTreeParams tree = OduTreeDefaults();  // tree.branching = K, tree.depth = L
  OverSegmentationParams segmentation;         // Eq. (1) and the growing rule
  OduScoring scoring = OduScoring::kFusedVotes;
  bool cluster_queries = true;    // fused_votes: query every cluster of >= s_cluster keypoints (Sec. V-C)
  int s_cluster = 30;             // minimum cluster size, keypoints (paper: 20-30; [ref-code] 30, kept >= 30)
  bool include_full_doc = false;  // fused_votes: the whole image is one more query (early [ref-code])
  int votes_per_query = 10;       // top matches of each query that vote ([ref-code] votes_count)
  double unknown_threshold = 0.5;  // the best label score below it is "unknown" (paper Sec. VI; [ref-code] 0.3)

  /// Names the bad field (s_cluster < 1, K < 2, L < 1, r2_min > r2_max, nothing to query, ...).
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("detector", detector);
    f("tree", tree);
    f("segmentation", segmentation);
    f("scoring", scoring);
    f("cluster_queries", cluster_queries);
    f("s_cluster", s_cluster);
    f("include_full_doc", include_full_doc);
    f("votes_per_query", votes_per_query);
    f("unknown_threshold", unknown_threshold);
  }
};

/// What one query found besides the ranking: the over-segmentation's numbers.
struct OduQueryDetail {
  RetrievalResult result;
  int keypoints = 0;
  double radius_px = 0.0;     // the growing radius used
  int clusters = 0;           // clusters grown (every size)
  int clusters_queried = 0;   // clusters of >= s_cluster keypoints
  double best_total = 0.0;    // the best label score (fused total or 2 - s)
  // The over-segmentation behind the clusters (empty unless clusters were grown): the query's keypoint
  // positions (pixels of the query image) and the cluster of each, 0-based, in GrowRegions' numbering.
  std::vector<PointUv> keypoint_uv;
  std::vector<int> keypoint_cluster;
};

class OduFinder final : public LocalFeatureRetriever {
 public:
  static constexpr const char* kName = "p07_odufinder";

  static Result<std::unique_ptr<ImageRetriever>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit OduFinder(const OduFinderParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Trains the tree on every database descriptor (seed StreamSeed(database[0].sample.seed, Name(),
  /// "tree")) and adds each image as one document labelled by its sample's label.
  Status Train(const std::vector<LabeledSample>& database) override;
  RetrievalResult Query(const Sample& query) const override { return QueryDetailed(query).result; }
  /// Adds documents with the trained tree unchanged (idf recomputed). Error before Train.
  Status AddDocuments(const std::vector<LabeledSample>& more) override;

  OduQueryDetail QueryDetailed(const Sample& query) const;

  /// What Train and Query do after feature extraction, for callers that hold the features (the
  /// benchmarks): the tree trained on every document's rows with `seed`, and one query's fusion.
  struct Document {
    std::string label, id;
    std::shared_ptr<const LocalFeatures> features;
  };
  /// Table I's training time, split: the hierarchical k-means, then the documents and idf weights.
  struct TrainTimes {
    double tree_ms = 0.0, index_ms = 0.0;
  };
  Status TrainOnFeatures(const std::vector<Document>& documents, uint64_t seed, TrainTimes* times = nullptr);
  /// AddDocuments on features already extracted (the tree unchanged, idf recomputed). Error before Train.
  Status AddDocumentFeatures(const std::vector<Document>& more);
  /// Takes `trained`'s tree and documents instead of training (variants that differ only in how they
  /// query share one tree; AddDocuments on a shared tree is then an error for both). InvalidInput when
  /// `trained` is untrained or its tree params or detector differ from this one's.
  Status ShareTreeOf(const OduFinder& trained);
  /// Stages clustering, quantise and find are added to detail->result.times.
  void QueryFeatures(const LocalFeatures& features, const std::string& query_id, OduQueryDetail* detail) const;
  const OduFinderParams& params() const { return params_; }
  /// The trained tree (null before Train).
  const VocabularyTree* tree() const { return tree_.get(); }

 private:
  struct Entry {
    std::string label, id;
  };
  /// The query documents of one image: its clusters of >= s_cluster keypoints and/or the whole image.
  std::vector<cv::Mat> QueryDocuments(const LocalFeatures& f, const cv::Mat& rows, OduQueryDetail* detail) const;
  /// Ranks the labels from per-image totals (higher is better; 0 = no evidence).
  void RankLabels(const std::vector<double>& totals, OduQueryDetail* detail) const;

  OduFinderParams params_;
  std::vector<Entry> database_;  // by tree image index
  std::shared_ptr<VocabularyTree> tree_;
};

}  // namespace perceptbench::p07
