#include "methods/baselines/opencv_images/bf_ratio_retriever.h"

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "methods/baselines/opencv_images/feature_matching.h"

namespace perceptbench {

Status BfRatioParams::Validate() const {
  PB_RETURN_IF_ERROR(params::Nested("detector", detector.Validate()));
  if (!(ratio > 0.0 && ratio <= 1.0)) {
    return params::FieldError("ratio", "must be in (0, 1], got " + params::FormatNumber(ratio));
  }
  return Status::Ok();
}

Result<std::unique_ptr<ImageRetriever>> BfRatioRetriever::Create(const nlohmann::json& j) {
  return params::CreateMethod<ImageRetriever, BfRatioRetriever, BfRatioParams>(j);
}

BfRatioRetriever::BfRatioRetriever(const BfRatioParams& params)
    : LocalFeatureRetriever(params.detector), params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json BfRatioRetriever::ParamsJson() const { return params::ToJson(params_); }

Status BfRatioRetriever::Train(const std::vector<LabeledSample>& database) {
  Result<std::vector<FeatureEntry>> entries = ExtractDatabase(database);
  if (!entries.ok()) return entries.status();
  database_ = std::move(entries).value();
  return Status::Ok();
}

RetrievalResult BfRatioRetriever::Query(const Sample& query) const {
  RetrievalResult result;
  if (database_.empty()) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Query)");
    return result;
  }
  Result<std::shared_ptr<const LocalFeatures>> q = ExtractQuery(query, &result.times);
  if (!q.ok()) {
    result.status = q.status();
    return result;
  }
  ScopedStageTimer timer(&result.times, "matching");
  std::map<std::string, LabelScore> best;
  try {
    for (const FeatureEntry& e : database_) {
      const int matches = RatioTestMatches(*q.value(), *e.features, params_.ratio);
      auto it = best.find(e.label);
      if (it == best.end() || matches > it->second.score) {
        LabelScore s;
        s.label = e.label;
        s.score = matches;
        s.nearest_id = e.id;
        best[e.label] = s;
      }
    }
  } catch (const std::exception& ex) {
    result.status = InternalError(std::string(kName) + ": sample \"" + query.id + "\": OpenCV: " + ex.what());
    return result;
  }
  FillRanking(best, 0.0, &result);  // 0 matches: no evidence
  return result;
}

}  // namespace perceptbench
