#include "methods/p07_odufinder/odufinder.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "methods/baselines/opencv_images/feature_matching.h"

namespace perceptbench::p07 {

VocabularyTreeParams OduTreeDefaults() {
  VocabularyTreeParams t;
  t.branching = 5;
  t.depth = 5;
  t.scoring_levels = 1;
  t.norm = VocabularyNorm::kL1;
  t.weighting = VocabularyWeighting::kTfIdf;
  t.idf_on_db_vectors = false;
  return t;
}

Status OduFinderParams::Validate() const {
  PB_RETURN_IF_ERROR(params::Nested("detector", detector.Validate()));
  PB_RETURN_IF_ERROR(params::Nested("tree", tree.Validate()));
  PB_RETURN_IF_ERROR(params::Nested("segmentation", segmentation.Validate()));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("s_cluster", s_cluster, 1));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("votes_per_query", votes_per_query, 1));
  PB_RETURN_IF_ERROR(params::RequireFinite("unknown_threshold", unknown_threshold));
  if (scoring == OduScoring::kFusedVotes && !cluster_queries && !include_full_doc) {
    return params::FieldError("cluster_queries", "fused_votes needs cluster_queries or include_full_doc (no query)");
  }
  return Status::Ok();
}

Result<std::unique_ptr<ImageRetriever>> OduFinder::Create(const nlohmann::json& j) {
  return params::CreateMethod<ImageRetriever, OduFinder, OduFinderParams>(j);
}

OduFinder::OduFinder(const OduFinderParams& params) : LocalFeatureRetriever(params.detector), params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json OduFinder::ParamsJson() const { return params::ToJson(params_); }

Status OduFinder::Train(const std::vector<LabeledSample>& database) {
  Result<std::vector<FeatureEntry>> extracted = ExtractDatabase(database);
  if (!extracted.ok()) return extracted.status();
  std::vector<Document> documents;
  for (const FeatureEntry& e : extracted.value()) documents.push_back({e.label, e.id, e.features});
  return TrainOnFeatures(documents, StreamSeed(database.front().sample.seed, kName, "tree"));
}

Status OduFinder::TrainOnFeatures(const std::vector<Document>& documents, uint64_t seed, TrainTimes* times) {
  using Clock = std::chrono::steady_clock;
  using Ms = std::chrono::duration<double, std::milli>;
  std::vector<Entry> entries;
  std::vector<cv::Mat> images;
  cv::Mat all;
  DescriptorElement element = DescriptorElement::kFloat;
  for (const Document& e : documents) {
    entries.push_back({e.label, e.id});
    images.push_back(DescriptorRows(*e.features));
    if (!e.features->empty()) all.push_back(images.back()), element = e.features->element;
  }
  if (all.empty()) return InvalidInput(std::string(kName) + ": no database image has a local feature");
  try {
    const auto t0 = Clock::now();
    Result<VocabularyTree> tree = VocabularyTree::Train(all, params_.tree, seed, TreeKindOf(element));
    if (!tree.ok()) return tree.status().WithContext(kName);
    all.release();
    const auto t1 = Clock::now();
    Result<int> added = tree->AddImages(images);
    if (!added.ok()) return added.status().WithContext(kName);
    if (times != nullptr) *times = TrainTimes{Ms(t1 - t0).count(), Ms(Clock::now() - t1).count()};
    tree_ = std::make_shared<VocabularyTree>(std::move(tree).value());
  } catch (const std::exception& e) {
    return InternalError(std::string(kName) + ": OpenCV: " + e.what());
  }
  database_ = std::move(entries);
  return Status::Ok();
}

Status OduFinder::AddDocuments(const std::vector<LabeledSample>& more) {
  if (tree_ == nullptr) return InvalidInput(std::string(kName) + ": AddDocuments before a successful Train");
  Result<std::vector<FeatureEntry>> extracted = ExtractDatabase(more);
  if (!extracted.ok()) return extracted.status();
  std::vector<Document> documents;
  for (const FeatureEntry& e : extracted.value()) documents.push_back({e.label, e.id, e.features});
  return AddDocumentFeatures(documents);
}

Status OduFinder::AddDocumentFeatures(const std::vector<Document>& more) {
  if (tree_ == nullptr) return InvalidInput(std::string(kName) + ": AddDocuments before a successful Train");
  if (tree_.use_count() > 1) return InvalidInput(std::string(kName) + ": AddDocuments on a tree shared by ShareTreeOf");
  std::vector<cv::Mat> images;
  for (const Document& e : more) images.push_back(DescriptorRows(*e.features));
  Result<int> added = tree_->AddImages(images);
  if (!added.ok()) return added.status().WithContext(kName);
  for (const Document& e : more) database_.push_back({e.label, e.id});
  return Status::Ok();
}

Status OduFinder::ShareTreeOf(const OduFinder& trained) {
  if (trained.tree_ == nullptr) return InvalidInput(std::string(kName) + ": ShareTreeOf an untrained finder");
  if (params::ToJson(trained.params_.tree) != params::ToJson(params_.tree) ||
      params::ToJson(trained.params_.detector) != params::ToJson(params_.detector)) {
    return InvalidInput(std::string(kName) + ": ShareTreeOf a finder with other tree or detector params");
  }
  tree_ = trained.tree_;
  database_ = trained.database_;
  return Status::Ok();
}

void OduFinder::RankLabels(const std::vector<double>& totals, OduQueryDetail* detail) const {
  std::map<std::string, LabelScore> best;
  for (size_t image = 0; image < database_.size(); ++image) {
    const Entry& e = database_[image];
    auto it = best.find(e.label);
    if (it == best.end() || totals[image] > it->second.score) {
      LabelScore s;
      s.label = e.label;
      s.score = totals[image];
      s.nearest_id = e.id;
      best[e.label] = s;
    }
  }
  RetrievalResult& r = detail->result;
  FillRanking(best, 0.0, &r);  // a total of 0: no vote (fused) or no shared word (2 - s = 0)
  detail->best_total = r.with_evidence > 0 ? r.ranking.front().score : 0.0;
  r.unknown = r.with_evidence == 0 || detail->best_total < params_.unknown_threshold;
}

namespace {

// The rows of `rows` whose cluster is `id`, as one matrix.
cv::Mat ClusterRows(const cv::Mat& rows, const std::vector<int>& cluster, int id, int size) {
  cv::Mat doc(size, rows.cols, rows.type());
  int k = 0;
  for (size_t i = 0; i < cluster.size(); ++i) {
    if (cluster[i] == id) rows.row(static_cast<int>(i)).copyTo(doc.row(k++));
  }
  return doc;
}

}  // namespace

OduQueryDetail OduFinder::QueryDetailed(const Sample& query) const {
  OduQueryDetail d;
  if (tree_ == nullptr) {
    d.result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Query)");
    return d;
  }
  Result<std::shared_ptr<const LocalFeatures>> q = ExtractQuery(query, &d.result.times);
  if (!q.ok()) {
    d.result.status = q.status();
    return d;
  }
  QueryFeatures(*q.value(), query.id, &d);
  return d;
}

std::vector<cv::Mat> OduFinder::QueryDocuments(const LocalFeatures& f, const cv::Mat& rows, OduQueryDetail* d) const {
  std::vector<cv::Mat> docs;
  if (f.empty()) return docs;
  const bool fused = params_.scoring == OduScoring::kFusedVotes;
  if (fused && params_.cluster_queries) {
    std::vector<PointUv> uv;
    uv.reserve(f.size());
    for (const Keypoint& k : f.keypoints) uv.push_back({k.u, k.v});
    d->keypoint_uv = uv;
    d->radius_px = GrowingRadiusPx(d->keypoints, params_.segmentation);
    d->keypoint_cluster =
        GrowRegions(uv, d->radius_px, params_.segmentation.core_rule, params_.segmentation.core_min_unassigned);
    const std::vector<int>& cluster = d->keypoint_cluster;
    std::vector<int> sizes;
    for (const int c : cluster) {
      if (c >= static_cast<int>(sizes.size())) sizes.resize(static_cast<size_t>(c) + 1, 0);
      ++sizes[c];
    }
    d->clusters = static_cast<int>(sizes.size());
    for (int c = 0; c < d->clusters; ++c) {
      if (sizes[c] < params_.s_cluster) continue;
      docs.push_back(ClusterRows(rows, cluster, c, sizes[c]));
      ++d->clusters_queried;
    }
  }
  if (!fused || params_.include_full_doc) docs.push_back(rows);
  return docs;
}

void OduFinder::QueryFeatures(const LocalFeatures& f, const std::string& query_id, OduQueryDetail* d) const {
  RetrievalResult& result = d->result;
  if (tree_ == nullptr) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Query)");
    return;
  }
  d->keypoints = static_cast<int>(f.size());
  std::vector<double> totals(database_.size(), 0.0);
  try {
    const cv::Mat rows = DescriptorRows(f);
    std::vector<cv::Mat> docs;
    {
      ScopedStageTimer timer(&result.times, "clustering");
      docs = QueryDocuments(f, rows, d);
    }
    const bool single = params_.scoring == OduScoring::kSingleDocument;
    std::vector<VocabularyTree::WordHistogram> words;
    {
      ScopedStageTimer timer(&result.times, "quantise");
      for (const cv::Mat& doc : docs) {
        Result<VocabularyTree::WordHistogram> w = tree_->QuantizeToWords(doc);
        if (!w.ok()) {
          result.status = w.status().WithContext(std::string(kName) + ": sample \"" + query_id + "\"");
          return;
        }
        words.push_back(std::move(w).value());
      }
    }
    ScopedStageTimer timer(&result.times, "find");
    for (const VocabularyTree::WordHistogram& w : words) {
      for (const VocabularyMatch& match : tree_->Find(w, single ? 0 : static_cast<size_t>(params_.votes_per_query))) {
        totals[match.image] += 2.0 - match.score;
      }
    }
  } catch (const std::exception& e) {
    result.status = InternalError(std::string(kName) + ": sample \"" + query_id + "\": OpenCV: " + e.what());
    return;
  }
  RankLabels(totals, d);
}

}  // namespace perceptbench::p07
