#include "methods/baselines/opencv_images/vocabulary_tree_retriever.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <exception>
#include <limits>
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

namespace perceptbench {

Status VocabularyTreeRetrieverParams::Validate() const {
  PB_RETURN_IF_ERROR(params::Nested("detector", detector.Validate()));
  PB_RETURN_IF_ERROR(params::Nested("tree", tree.Validate()));
  return Status::Ok();
}

Result<std::unique_ptr<ImageRetriever>> VocabularyTreeRetriever::Create(const nlohmann::json& j) {
  return params::CreateMethod<ImageRetriever, VocabularyTreeRetriever, VocabularyTreeRetrieverParams>(j);
}

VocabularyTreeRetriever::VocabularyTreeRetriever(const VocabularyTreeRetrieverParams& params)
    : LocalFeatureRetriever(params.detector), params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json VocabularyTreeRetriever::ParamsJson() const { return params::ToJson(params_); }

Status VocabularyTreeRetriever::Train(const std::vector<LabeledSample>& database) {
  Result<std::vector<FeatureEntry>> extracted = ExtractDatabase(database);
  if (!extracted.ok()) return extracted.status();
  std::vector<Entry> entries;
  std::vector<cv::Mat> images;
  cv::Mat all;
  DescriptorElement element = DescriptorElement::kFloat;
  for (const FeatureEntry& e : extracted.value()) {
    entries.push_back({e.label, e.id});
    images.push_back(DescriptorRows(*e.features));
    if (!e.features->empty()) all.push_back(images.back()), element = e.features->element;
  }
  if (all.empty()) return InvalidInput(std::string(kName) + ": no database image has a local feature");
  try {
    Result<VocabularyTree> tree = VocabularyTree::Train(all, params_.tree, StreamSeed(database.front().sample.seed, kName, "tree"),
                                                        TreeKindOf(element));
    if (!tree.ok()) return tree.status().WithContext(kName);
    Result<int> added = tree->AddImages(images);
    if (!added.ok()) return added.status().WithContext(kName);
    tree_ = std::make_shared<const VocabularyTree>(std::move(tree).value());
  } catch (const std::exception& e) {
    return InternalError(std::string(kName) + ": OpenCV: " + e.what());
  }
  database_ = std::move(entries);
  return Status::Ok();
}

RetrievalResult VocabularyTreeRetriever::Query(const Sample& query) const {
  RetrievalResult result;
  if (tree_ == nullptr) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Query)");
    return result;
  }
  Result<std::shared_ptr<const LocalFeatures>> q = ExtractQuery(query, &result.times);
  if (!q.ok()) {
    result.status = q.status();
    return result;
  }
  ScopedStageTimer timer(&result.times, "tree_query");
  Result<std::vector<VocabularyMatch>> matches = tree_->Query(DescriptorRows(*q.value()));
  if (!matches.ok()) {
    result.status = matches.status().WithContext(std::string(kName) + ": sample \"" + query.id + "\"");
    return result;
  }
  std::map<std::string, LabelScore> best;
  for (const VocabularyMatch& m : matches.value()) {  // ascending score: the first image of a label is its best
    const Entry& e = database_.at(static_cast<size_t>(m.image));
    if (best.count(e.label) > 0) continue;
    LabelScore s;
    s.label = e.label;
    s.score = -m.score;
    s.distance = m.score;
    s.nearest_id = e.id;
    best.emplace(e.label, s);
  }
  // A label whose best image shares no word with the query scores the maximum distance: no evidence.
  FillRanking(best, params_.tree.norm == VocabularyNorm::kL1 ? -2.0 : -std::sqrt(2.0), &result);
  return result;
}

}  // namespace perceptbench
