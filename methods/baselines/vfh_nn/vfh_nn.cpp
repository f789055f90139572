// The VFHEstimation translation unit (PCL's precompiled instantiation; no impl/*.hpp included). The
// voxel grid and normals come from methods/api/oriented_cloud.cpp.
#include "methods/baselines/vfh_nn/vfh_nn.h"

#include <pcl/features/vfh.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "methods/api/input_check.h"
#include "methods/api/label_ranking.h"
#include "methods/api/oriented_cloud.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

double HistogramDistance(HistogramMetric metric, const std::vector<float>& a, const std::vector<float>& b) {
  PB_CHECK(a.size() == b.size()) << "histogram sizes differ: " << a.size() << " vs " << b.size();
  return HistogramDistance(metric, a.data(), b.data(), a.size());
}

double HistogramDistance(HistogramMetric metric, const float* a, const float* b, size_t bins) {
  double sum = 0.0;
  switch (metric) {
    case HistogramMetric::kL1:
      for (size_t i = 0; i < bins; ++i) sum += std::abs(double(a[i]) - double(b[i]));
      break;
    case HistogramMetric::kChiSquare:
      for (size_t i = 0; i < bins; ++i) {
        const double s = double(a[i]) + double(b[i]);
        if (s != 0.0) {
          const double d = double(a[i]) - double(b[i]);
          sum += d * d / s;
        }
      }
      break;
    case HistogramMetric::kHistogramIntersection: {
      double mass = 0.0, mass_b = 0.0;
      for (size_t i = 0; i < bins; ++i) {
        sum += std::min(double(a[i]), double(b[i]));
        mass += double(a[i]);
        mass_b += double(b[i]);
      }
      if (mass <= 0.0) return mass_b <= 0.0 ? 0.0 : 1.0;
      return 1.0 - sum / mass;
    }
  }
  return sum;
}

Status VfhNnParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_leaf_m", voxel_leaf_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("normal_radius_m", normal_radius_m, 0.0, 1.0));
  if (!(normal_radius_m > voxel_leaf_m)) {
    return params::FieldError("normal_radius_m", "must be > voxel_leaf_m (" + params::FormatNumber(voxel_leaf_m) +
                                                     "), got " + params::FormatNumber(normal_radius_m));
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 3));  // a normal needs 3 points
  return Status::Ok();
}

namespace {

std::string SampleContext(const Sample& sample) {
  return std::string(VfhNnClassifier::kName) + ": sample \"" + sample.id + "\"";
}

Result<std::vector<float>> ComputeVfhUnchecked(const Sample& sample, const VfhNnParams& params, StageTimes* times) {
  OrientedCloudOptions options;
  options.voxel_leaf_m = params.voxel_leaf_m;
  options.normal_radius_m = params.normal_radius_m;
  options.min_points = params.min_points;
  PB_ASSIGN_OR_RETURN(const auto with_normals, MakeOrientedCloud(sample, VfhNnClassifier::kName, options, times));

  // ---- VFH (Rusu 2010): viewpoint at the sensor origin ----
  std::vector<float> histogram(kVfhBins, 0.0f);
  {
    ScopedStageTimer timer(times, "descriptor");
    pcl::VFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::VFHSignature308> vfh;
    vfh.setInputCloud(with_normals);
    vfh.setInputNormals(with_normals);
    vfh.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    vfh.setViewPoint(0.0f, 0.0f, 0.0f);
    vfh.setNormalizeBins(params.normalize_bins);
    vfh.setNormalizeDistance(params.normalize_distances);
    vfh.setFillSizeComponent(params.fill_size_component);
    pcl::PointCloud<pcl::VFHSignature308> signature;
    vfh.compute(signature);
    if (signature.size() != 1) {
      return InternalError(SampleContext(sample) + ": VFHEstimation returned " + std::to_string(signature.size()) +
                           " signatures");
    }
    for (int i = 0; i < kVfhBins; ++i) {
      const float v = signature[0].histogram[i];
      if (!std::isfinite(v)) {
        return InternalError(SampleContext(sample) + ": VFHEstimation produced a non-finite bin " + std::to_string(i));
      }
      histogram[i] = v;
    }
  }
  return histogram;
}

}  // namespace

Result<std::vector<float>> ComputeVfh(const Sample& sample, const VfhNnParams& params, StageTimes* times) {
  PB_CHECK(params.Validate().ok()) << params.Validate().message();
  try {
    return ComputeVfhUnchecked(sample, params, times);
  } catch (const std::exception& e) {  // PCL reports some failures by throwing (pcl::PCLException)
    return InternalError(SampleContext(sample) + ": PCL threw: " + e.what());
  }
}

Result<std::unique_ptr<ObjectClassifier>> VfhNnClassifier::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<ObjectClassifier, VfhNnClassifier, VfhNnParams>(params_json);
}

VfhExtractor::VfhExtractor(const VfhNnParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

std::string VfhExtractor::ParamsKey() const {
  nlohmann::json j = params::ToJson(params_);
  j.erase("metric");  // the search's, not the descriptor's
  return j.dump();
}

Result<DescriptorPtr> VfhExtractor::Extract(const Sample& sample, StageTimes* times) const {
  PB_ASSIGN_OR_RETURN(std::vector<float> histogram, ComputeVfh(sample, params_, times));
  return Share(Result<Descriptor>(Descriptor::Single(std::move(histogram))));
}

VfhNnClassifier::VfhNnClassifier(const VfhNnParams& params)
    : params_(params), extractor_(std::make_shared<const VfhExtractor>(params)) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json VfhNnClassifier::ParamsJson() const { return params::ToJson(params_); }

void VfhNnClassifier::UseExtractionCache(std::shared_ptr<ExtractionCache> cache) {
  PB_CHECK(cache != nullptr);
  extractor_ = WithCache(extractor_, cache);
}

Status VfhNnClassifier::Train(const std::vector<LabeledSample>& training) {
  PB_RETURN_IF_ERROR(CheckTrainingSet(kName, training));
  std::vector<Entry> database;
  database.reserve(training.size());
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    const std::string context = TrainingSampleContext(kName, training, i);
    Result<DescriptorPtr> descriptor = extractor_->Extract(s.sample, nullptr);
    if (!descriptor.ok()) return Status(descriptor.status().code(), context + ": " + descriptor.status().message());
    database.push_back(Entry{s.sample.id, s.label, std::move(descriptor).value()});
  }
  database_ = std::move(database);
  return Status::Ok();
}

ClassificationResult VfhNnClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  if (database_.empty()) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Classify)");
    return result;
  }
  Result<DescriptorPtr> descriptor = extractor_->Extract(sample, &result.times);
  if (!descriptor.ok()) {
    result.status = descriptor.status();
    return result;
  }
  ScopedStageTimer timer(&result.times, "search");
  // Closest training view per label; on equal distances the earlier training view wins.
  const Descriptor& query = *descriptor.value();
  NearestPerLabel best;
  for (const Entry& entry : database_) {
    PB_CHECK(entry.descriptor->dims == query.dims) << "VFH of " << entry.descriptor->dims << " bins";
    best.Offer(entry.label, HistogramDistance(params_.metric, query.row(0), entry.descriptor->row(0), query.dims),
               entry.id);
  }
  result.ranking = best.Ranking();
  return result;
}

}  // namespace perceptbench
