// P01NnClassifier (p01_classifier.h).
#include "methods/p01_cvfh/p01_classifier.h"

#include <algorithm>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "methods/api/input_check.h"
#include "methods/api/label_ranking.h"
#include "methods/api/oriented_cloud.h"
#include "datasets/core/params_codec.h"
#include "methods/p01_cvfh/histogram_metric.h"

namespace perceptbench::p01 {

Status P01NnParams::Validate() const { return AsRecognizerParams().Validate(); }

P01Params P01NnParams::AsRecognizerParams() const {
  P01Params p;
  p.descriptor = descriptor;
  p.voxel_leaf_m = voxel_leaf_m;
  p.normal_radius_m = normal_radius_m;
  p.min_points = min_points;
  p.regions = regions;
  p.vfh_normalize_bins = vfh_normalize_bins;
  p.esf_seed = esf_seed;
  return p;
}

Result<std::unique_ptr<ObjectClassifier>> P01NnClassifier::Create(P01Descriptor descriptor, const nlohmann::json& j) {
  P01NnParams p;
  p.descriptor = descriptor;
  PB_RETURN_IF_ERROR(params::UpdateFromJson(j, &p));
  PB_RETURN_IF_ERROR(p.Validate());
  return std::unique_ptr<ObjectClassifier>(std::make_unique<P01NnClassifier>(p));
}
Result<std::unique_ptr<ObjectClassifier>> P01NnClassifier::CreateCvfh(const nlohmann::json& j) {
  return Create(P01Descriptor::kCvfh, j);
}
Result<std::unique_ptr<ObjectClassifier>> P01NnClassifier::CreateVfh(const nlohmann::json& j) {
  return Create(P01Descriptor::kVfh263, j);
}
Result<std::unique_ptr<ObjectClassifier>> P01NnClassifier::CreateEsf(const nlohmann::json& j) {
  return Create(P01Descriptor::kEsf, j);
}

P01NnClassifier::P01NnClassifier(const P01NnParams& params)
    : params_(params), extractor_(std::make_shared<const P01DescriptorExtractor>(params, Name())) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
P01NnClassifier::~P01NnClassifier() = default;

std::string P01NnClassifier::Name() const { return std::string(P01MethodName(params_.descriptor)) + "_nn"; }

nlohmann::json P01NnClassifier::ParamsJson() const { return params::ToJson(params_); }

P01DescriptorExtractor::P01DescriptorExtractor(const P01NnParams& params, std::string method)
    : params_(params), method_(std::move(method)) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

std::string P01DescriptorExtractor::Name() const { return P01MethodName(params_.descriptor); }

std::string P01DescriptorExtractor::ParamsKey() const { return params::ToJson(params_).dump(); }

Result<DescriptorPtr> P01DescriptorExtractor::Extract(const Sample& sample, StageTimes* times) const {
  const P01Params p = params_.AsRecognizerParams();
  const std::string context = method_ + ": sample \"" + sample.id + "\"";
  PB_ASSIGN_OR_RETURN(auto cloud, MakeOrientedCloud(sample, method_, OrientedCloudOptionsFrom(p), times));
  ScopedStageTimer timer(times, "descriptor");
  try {
    Result<std::vector<DescriptorRegion>> regions = ComputeDescriptors(*cloud, p);
    if (!regions.ok()) return Status(regions.status().code(), context + ": " + regions.status().message());
    if (regions->empty()) return InvalidInput(context + ": no descriptor");
    Descriptor out;
    for (const DescriptorRegion& r : regions.value()) {
      if (r.histogram.empty() || (out.dims != 0 && r.histogram.size() != out.dims)) {
        return InternalError(context + ": region histograms of " + std::to_string(out.dims) + " and " +
                             std::to_string(r.histogram.size()) + " bins");
      }
      out.AppendRow(r.histogram);
    }
    return Share(Result<Descriptor>(std::move(out)));
  } catch (const std::exception& e) {
    return InternalError(context + ": PCL threw: " + e.what());
  }
}

void P01NnClassifier::UseExtractionCache(std::shared_ptr<ExtractionCache> cache) {
  PB_CHECK(cache != nullptr);
  extractor_ = WithCache(extractor_, cache);
}

Status P01NnClassifier::Train(const std::vector<LabeledSample>& training) {
  const std::string name = Name();
  PB_RETURN_IF_ERROR(CheckTrainingSet(name, training));
  std::vector<Entry> database;
  database.reserve(training.size());
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    const std::string context = TrainingSampleContext(name, training, i);
    Result<DescriptorPtr> h = extractor_->Extract(s.sample, nullptr);
    if (!h.ok()) return Status(h.status().code(), context + ": " + h.status().message());
    database.push_back(Entry{s.sample.id, s.label, std::move(h).value()});
  }
  database_ = std::move(database);
  return Status::Ok();
}

ClassificationResult P01NnClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  const std::string name = Name();
  if (database_.empty()) {
    result.status = InvalidInput(name + ": not trained (Train must succeed before Classify)");
    return result;
  }
  Result<DescriptorPtr> h = extractor_->Extract(sample, &result.times);
  if (!h.ok()) {
    result.status = h.status();
    return result;
  }
  ScopedStageTimer timer(&result.times, "search");
  // Closest training view per label (Eq. 7, min over region pairs); earlier views win ties.
  const Descriptor& query = *h.value();
  NearestPerLabel best;
  for (const Entry& entry : database_) {
    double d = 2.0;  // above any Eq. 7 distance
    if (entry.histograms->dims == query.dims) {
      for (size_t a = 0; a < query.rows(); ++a) {
        for (size_t b = 0; b < entry.histograms->rows(); ++b) {
          d = std::min(d, P01HistogramDistance(query.row(a), entry.histograms->row(b), query.dims));
        }
      }
    }
    if (d > 1.0) continue;
    best.Offer(entry.label, d, entry.id);
  }
  result.ranking = best.Ranking();
  if (result.ranking.empty()) result.status = InternalError(name + ": sample \"" + sample.id + "\": no comparable descriptor");
  return result;
}

}  // namespace perceptbench::p01
