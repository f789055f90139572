// Params, similarities and the shared train / vote logic of p03_spin_images and p03_fpfh. No PCL
// feature headers here (those are in spin_images.cpp and fpfh.cpp).
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"
#include "methods/p03_lidar_templates/local_descriptors.h"

namespace perceptbench {

namespace {
constexpr double kSpacingPerSupport = 0.3 / 5.0;  // the paper's 30 cm regions over a 5 m support

Status ValidateCommon(int max_keypoints, int normal_k, int k, int min_points) {
  PB_RETURN_IF_ERROR(params::RequireInRange("max_keypoints", max_keypoints, 0, 1e6));
  PB_RETURN_IF_ERROR(params::RequireInRange("normal_k", normal_k, 3, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("k", k, 1, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_points", min_points, 3, 1e7));
  return Status::Ok();
}
}  // namespace

Status SpinImagesParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("support_m", support_m, 0.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("keypoint_spacing_m", keypoint_spacing_m, 0.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("lambda", lambda, 0.0));
  return ValidateCommon(max_keypoints, normal_k, k, min_points);
}

Status FpfhParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("radius_m", radius_m, 0.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("subsample_spacing_m", subsample_spacing_m, 0.0, 1000.0));
  return ValidateCommon(max_keypoints, normal_k, k, min_points);
}

double SpinImageSimilarity(const std::vector<float>& a, const std::vector<float>& b, double lambda) {
  PB_CHECK(a.size() == b.size()) << "spin image sizes differ: " << a.size() << " vs " << b.size();
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0.0f) || !(b[i] > 0.0f)) continue;  // only bins both images fill (J&H overlap)
    const double x = a[i], y = b[i];
    n += 1;
    sa += x;
    sb += y;
    saa += x * x;
    sbb += y * y;
    sab += x * y;
  }
  if (n <= 3) return -std::numeric_limits<double>::infinity();
  const double den = std::sqrt(std::max(0.0, n * saa - sa * sa)) * std::sqrt(std::max(0.0, n * sbb - sb * sb));
  double r = den > 0.0 ? (n * sab - sa * sb) / den : 0.0;
  r = std::clamp(r, 0.0, 1.0 - 1e-12);
  const double z = std::atanh(r);
  return z * z - lambda / (n - 3.0);
}

double HistogramIntersection(const std::vector<float>& a, const std::vector<float>& b) {
  PB_CHECK(a.size() == b.size()) << "histogram sizes differ: " << a.size() << " vs " << b.size();
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::min(a[i], b[i]);
  return sum;
}

Result<std::vector<std::vector<float>>> P03LocalVoteClassifier::DescribeAt(const p03::Cloud& segment, const Sample& sample,
                                                                           double support_m, double spacing_m) const {
  const Common c = common();
  try {
    PB_ASSIGN_OR_RETURN(const p03::OrientedRegions regions,
                        p03::MakeOrientedRegions(segment, Name(), sample.id, spacing_m, c.normal_k, c.max_keypoints,
                                                 sample.seed));
    return DescribeRegions(regions, sample.id, support_m);
  } catch (const std::exception& e) {  // PCL reports some failures by throwing (pcl::PCLException)
    return InternalError(Name() + ": sample \"" + sample.id + "\": PCL threw: " + e.what());
  }
}

Result<std::vector<std::vector<float>>> P03LocalVoteClassifier::Describe(const Sample& sample) const {
  if (!(support_m_ > 0.0)) return InvalidInput(Name() + ": not trained (Train must succeed before Classify)");
  PB_ASSIGN_OR_RETURN(const p03::Segment segment,
                      p03::PrepareSegment(sample, Name(), static_cast<size_t>(common().min_points), /*world_frame=*/false));
  return DescribeAt(*segment.points, sample, support_m_, spacing_m_);
}

Status P03LocalVoteClassifier::Train(const std::vector<LabeledSample>& training) {
  if (training.empty()) return InvalidInput(Name() + ": no training samples");
  auto context = [&](size_t i) {
    return Name() + ": training sample " + std::to_string(i) + " of " + std::to_string(training.size()) + " (\"" +
           training[i].sample.id + "\", label \"" + training[i].label + "\")";
  };
  std::vector<p03::Cloud::Ptr> segments;
  for (size_t i = 0; i < training.size(); ++i) {
    if (training[i].label.empty()) return InvalidInput(context(i) + ": empty label");
    Result<p03::Segment> segment = p03::PrepareSegment(training[i].sample, Name(),
                                                       static_cast<size_t>(common().min_points), /*world_frame=*/false);
    if (!segment.ok()) return Status(segment.status().code(), context(i) + ": " + segment.status().message());
    segments.push_back(segment.value().points);
  }
  auto [support, spacing] = configured_scale();
  if (!(support > 0.0)) support = p03::MedianDiagonal(segments);
  if (!(spacing > 0.0)) spacing = support * kSpacingPerSupport;
  if (!(support > 0.0) || !(spacing > 0.0)) return InvalidInput(Name() + ": training segments have no extent");
  p03::RegionVoteDatabase database;
  for (size_t i = 0; i < training.size(); ++i) {
    Result<std::vector<std::vector<float>>> d = DescribeAt(*segments[i], training[i].sample, support, spacing);
    if (!d.ok()) return Status(d.status().code(), context(i) + ": " + d.status().message());
    database.Add(training[i].label, std::move(d).value());
  }
  if (database.empty()) return InvalidInput(Name() + ": no training region descriptors");
  database_ = std::move(database);
  support_m_ = support;
  spacing_m_ = spacing;
  return Status::Ok();
}

ClassificationResult P03LocalVoteClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  if (database_.empty()) {
    result.status = InvalidInput(Name() + ": not trained (Train must succeed before Classify)");
    return result;
  }
  ScopedStageTimer descriptor_timer(&result.times, "descriptor");
  Result<std::vector<std::vector<float>>> regions = Describe(sample);
  if (!regions.ok()) {
    result.status = regions.status();
    return result;
  }
  descriptor_timer.Stop();
  ScopedStageTimer search_timer(&result.times, "search");
  result.ranking = database_.Vote(regions.value(), common().k,
                                  [this](const std::vector<float>& a, const std::vector<float>& b) {
                                    return Similarity(a, b);
                                  });
  return result;
}

// ---- p03_spin_images ----
Result<std::unique_ptr<ObjectClassifier>> SpinImagesClassifier::Create(const nlohmann::json& params_json) {
  PB_ASSIGN_OR_RETURN(const SpinImagesParams p, params::FromJson<SpinImagesParams>(params_json));
  return std::unique_ptr<ObjectClassifier>(std::make_unique<SpinImagesClassifier>(p));
}
SpinImagesClassifier::SpinImagesClassifier(const SpinImagesParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
nlohmann::json SpinImagesClassifier::ParamsJson() const { return params::ToJson(params_); }
P03LocalVoteClassifier::Common SpinImagesClassifier::common() const {
  return {params_.max_keypoints, params_.normal_k, params_.k, params_.min_points};
}
std::pair<double, double> SpinImagesClassifier::configured_scale() const {
  return {params_.support_m, params_.keypoint_spacing_m};
}
double SpinImagesClassifier::Similarity(const std::vector<float>& a, const std::vector<float>& b) const {
  return SpinImageSimilarity(a, b, params_.lambda);
}

// ---- p03_fpfh ----
Result<std::unique_ptr<ObjectClassifier>> FpfhClassifier::Create(const nlohmann::json& params_json) {
  PB_ASSIGN_OR_RETURN(const FpfhParams p, params::FromJson<FpfhParams>(params_json));
  return std::unique_ptr<ObjectClassifier>(std::make_unique<FpfhClassifier>(p));
}
FpfhClassifier::FpfhClassifier(const FpfhParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
nlohmann::json FpfhClassifier::ParamsJson() const { return params::ToJson(params_); }
P03LocalVoteClassifier::Common FpfhClassifier::common() const {
  return {params_.max_keypoints, params_.normal_k, params_.k, params_.min_points};
}
std::pair<double, double> FpfhClassifier::configured_scale() const {
  return {params_.radius_m, params_.subsample_spacing_m};
}
double FpfhClassifier::Similarity(const std::vector<float>& a, const std::vector<float>& b) const {
  return HistogramIntersection(a, b);
}

}  // namespace perceptbench
