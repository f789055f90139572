#include "methods/p15_vosch/vosch_classifier.h"

#include <algorithm>
#include <array>
#include <map>
#include <utility>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "methods/api/label_ranking.h"
#include "methods/api/stage_times.h"
#include "datasets/core/params_codec.h"

namespace perceptbench::p15 {

Status LsmParams::Validate() const {
  PB_RETURN_IF_ERROR(params::Nested("features", features.Validate()));
  PB_RETURN_IF_ERROR(params::RequireInRange("pca_dims", pca_dims, 0, 100000));
  PB_RETURN_IF_ERROR(params::RequireInRange("subspace_dims", subspace_dims, 1, 100000));
  PB_RETURN_IF_ERROR(params::RequireInRange("block_voxels", block_voxels, 1, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("block_stride_voxels", block_stride_voxels, 1, block_voxels));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_block_voxels", min_block_voxels, 1, 1e9));
  PB_RETURN_IF_ERROR(params::RequireInRange("input_unit_roundoff", input_unit_roundoff, 0, 1e-3));
  return Status::Ok();
}

Status SvmParams::Validate() const {
  PB_RETURN_IF_ERROR(params::Nested("features", features.Validate()));
  PB_RETURN_IF_ERROR(params::RequireGreater("gamma", gamma, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("cost", cost, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("tolerance", tolerance, 1e-12, 1.0));
  return Status::Ok();
}

LsmParams DefaultLsmParams(DescriptorKind kind) {
  LsmParams p;
  if (kind == DescriptorKind::kGrsd2) {
    p.pca_dims = 0;                       // "GRSD2 was left uncompressed" (Sec. VI-B, VI-C)
    p.scaling = FeatureScaling::kNone;  // see LsmParams::scaling
  }
  return p;
}

SvmParams DefaultSvmParams(DescriptorKind kind) {
  SvmParams p;
  if (kind == DescriptorKind::kGrsd2) p.gamma = 0.5;  // Sec. V-B
  return p;
}

std::string MethodName(DescriptorKind descriptor, ClassifierKind classifier) {
  return "p15_" + DescriptorName(descriptor) + (classifier == ClassifierKind::kLsm ? "_lsm" : "_svm");
}

VoschClassifier::VoschClassifier(DescriptorKind descriptor, const LsmParams& params)
    : descriptor_(descriptor), classifier_(ClassifierKind::kLsm), lsm_params_(params) {
  PB_CHECK(lsm_params_.Validate().ok()) << lsm_params_.Validate().message();
  views_ = std::make_shared<const VoxelViewExtractor>(features(), Name());
}

VoschClassifier::VoschClassifier(DescriptorKind descriptor, const SvmParams& params)
    : descriptor_(descriptor), classifier_(ClassifierKind::kSvm), svm_params_(params) {
  PB_CHECK(svm_params_.Validate().ok()) << svm_params_.Validate().message();
  views_ = std::make_shared<const VoxelViewExtractor>(features(), Name());
}

namespace {

template <class P>
Result<P> ParamsFrom(P defaults, const nlohmann::json& j) {
  PB_RETURN_IF_ERROR(params::UpdateFromJson(j, &defaults));
  PB_RETURN_IF_ERROR(defaults.Validate());
  return defaults;
}

}  // namespace

Result<std::unique_ptr<ObjectClassifier>> VoschClassifier::CreateLsm(DescriptorKind descriptor,
                                                                     const nlohmann::json& params_json) {
  PB_ASSIGN_OR_RETURN(const LsmParams p, ParamsFrom(DefaultLsmParams(descriptor), params_json));
  return std::unique_ptr<ObjectClassifier>(std::make_unique<VoschClassifier>(descriptor, p));
}

Result<std::unique_ptr<ObjectClassifier>> VoschClassifier::CreateSvm(DescriptorKind descriptor,
                                                                     const nlohmann::json& params_json) {
  PB_ASSIGN_OR_RETURN(const SvmParams p, ParamsFrom(DefaultSvmParams(descriptor), params_json));
  return std::unique_ptr<ObjectClassifier>(std::make_unique<VoschClassifier>(descriptor, p));
}

nlohmann::json VoschClassifier::ParamsJson() const {
  return classifier_ == ClassifierKind::kLsm ? params::ToJson(lsm_params_) : params::ToJson(svm_params_);
}

const VoschFeatureParams& VoschClassifier::features() const {
  return classifier_ == ClassifierKind::kLsm ? lsm_params_.features : svm_params_.features;
}

namespace {

// The run's one LsmMomentsStore, kept in its extraction cache under a fixed key.
class MomentsStoreExtractor final : public Extractor<LsmMomentsStore> {
 public:
  std::string Name() const override { return "p15_lsm_moments_store"; }
  std::string ParamsKey() const override { return ""; }
  Result<std::shared_ptr<const LsmMomentsStore>> Extract(const Sample&, StageTimes*) const override {
    return std::shared_ptr<const LsmMomentsStore>(std::make_shared<const LsmMomentsStore>());
  }
};

}  // namespace

void VoschClassifier::UseExtractionCache(std::shared_ptr<ExtractionCache> cache) {
  PB_CHECK(cache != nullptr);
  views_ = WithCache(views_, cache);
  if (classifier_ == ClassifierKind::kLsm) {
    Sample key;
    key.id = "p15_lsm_moments_store";
    Result<std::shared_ptr<const LsmMomentsStore>> store = cache->Get(MomentsStoreExtractor(), key, nullptr);
    PB_CHECK(store.ok()) << store.status().message();
    moments_ = std::move(store).value();
  }
  cache_ = std::move(cache);
}

TrainingRowsExtractor VoschClassifier::RowsExtractor(const ColorThresholds& thresholds) const {
  if (classifier_ != ClassifierKind::kLsm) return TrainingRowsExtractor(views_, descriptor_, thresholds, nullptr);
  BlockSpec blocks;
  blocks.block_voxels = lsm_params_.block_voxels;
  blocks.block_stride_voxels = lsm_params_.block_stride_voxels;
  blocks.min_block_voxels = lsm_params_.min_block_voxels;
  return TrainingRowsExtractor(views_, descriptor_, thresholds, &blocks);
}

namespace {

std::string TrainingContext(const std::string& name, const std::vector<LabeledSample>& training, size_t i) {
  const LabeledSample& s = training[i];
  return name + ": training sample " + std::to_string(i) + " of " + std::to_string(training.size()) + " (\"" +
         s.sample.id + "\", label \"" + s.label + "\")";
}

std::vector<int> ViewClasses(const std::vector<LabeledSample>& training, const std::map<std::string, int>& label_index) {
  std::vector<int> out;
  out.reserve(training.size());
  for (const LabeledSample& s : training) out.push_back(label_index.at(s.label));
  return out;
}

}  // namespace

Status VoschClassifier::Train(const std::vector<LabeledSample>& training) {
  const std::string name = Name();
  if (training.empty()) return InvalidInput(name + ": no training samples");
  // ---- voxelise every view ----
  std::vector<std::shared_ptr<const VoxelizedView>> views;
  views.reserve(training.size());
  std::map<std::string, int> label_index;
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    if (s.label.empty()) return InvalidInput(TrainingContext(name, training, i) + ": empty label");
    Result<std::shared_ptr<const VoxelizedView>> view = views_->Extract(s.sample, nullptr);
    if (!view.ok()) return Status(view.status().code(), TrainingContext(name, training, i) + ": " + view.status().message());
    views.push_back(std::move(view).value());
    label_index.emplace(s.label, 0);
  }
  Trained next;
  for (auto& [label, index] : label_index) {
    index = static_cast<int>(next.labels.size());
    next.labels.push_back(label);
  }
  // ---- Otsu thresholds over every training voxel colour (Sec. IV-A) ----
  std::array<ChannelHistogram, 3> hist{};
  for (const auto& v : views) AccumulateColorHistogram(*v, &hist);
  for (int c = 0; c < 3; ++c) next.thresholds.rgb[c] = OtsuThreshold(hist[c]);

  // ---- training vectors (from the cache when there is one: folds with equal thresholds share them) ----
  const TrainingRowsExtractor rows_of = RowsExtractor(next.thresholds);
  const std::shared_ptr<const DescriptorExtractor> cached_rows =
      cache_ ? WithCache<Descriptor>(std::make_shared<const TrainingRowsExtractor>(rows_of), cache_) : nullptr;
  std::vector<std::vector<float>> rows;
  std::vector<int> classes;
  for (size_t i = 0; i < views.size(); ++i) {
    const int cls = label_index.at(training[i].label);
    std::vector<std::vector<float>> view_rows;
    if (cached_rows) {
      Result<DescriptorPtr> r = cached_rows->Extract(training[i].sample, nullptr);
      if (!r.ok()) return Status(r.status().code(), TrainingContext(name, training, i) + ": " + r.status().message());
      view_rows = r.value()->ToRows();
    } else {
      view_rows = rows_of.RowsOf(*views[i]);
    }
    for (auto& b : view_rows) {
      PB_CHECK(b.size() == size_t(DescriptorBins(descriptor_))) << "training row of " << b.size() << " bins";
      rows.push_back(std::move(b));
      classes.push_back(cls);
    }
  }
  if (rows.empty()) return InvalidInput(name + ": no training rows");
  const FeatureScaling scaling =
      classifier_ == ClassifierKind::kLsm ? lsm_params_.scaling : svm_params_.scaling;
  if (scaling == FeatureScaling::kMinMax) {
    next.scaler.Fit(rows);
  } else {
    next.scaler.SetIdentity(DescriptorBins(descriptor_));
  }
  const int num_classes = static_cast<int>(next.labels.size());
  if (classifier_ == ClassifierKind::kLsm) {
    Result<std::shared_ptr<const LsmBasis>> basis = LsmBasisOf(training, ViewClasses(training, label_index),
                                                               next.labels, rows, classes, next.scaler,
                                                               cached_rows.get());
    if (!basis.ok()) return basis.status().WithContext(name);
    next.lsm.TrainFromBasis(*basis.value(), lsm_params_.subspace_dims);
  } else {
    RbfSvmModel::Options options;
    options.gamma = svm_params_.gamma;
    options.cost = svm_params_.cost;
    options.tolerance = svm_params_.tolerance;
    options.shrinking = svm_params_.shrinking;
    const Status s = next.svm.Train(rows, classes, num_classes, next.scaler, options);
    if (!s.ok()) return s.WithContext(name);
  }
  trained_ = std::move(next);
  return Status::Ok();
}

Result<std::shared_ptr<const LsmBasis>> VoschClassifier::LsmBasisOf(
    const std::vector<LabeledSample>& training, const std::vector<int>& view_classes,
    const std::vector<std::string>& labels, const std::vector<std::vector<float>>& rows,
    const std::vector<int>& classes, const MinMaxScaler& scaler, const DescriptorExtractor* cached_rows) const {
  const auto accumulate = [&] {
    return LsmClassMoments::Of(rows, classes, static_cast<int>(labels.size()), DescriptorBins(descriptor_));
  };
  const double cut = EigenvalueCutForFloatInput(DescriptorBins(descriptor_), lsm_params_.input_unit_roundoff);
  if (!moments_) {
    return Share(LinearSubspaceModel::ComputeBasis(accumulate(), scaler, lsm_params_.pca_dims, cut));
  }
  PB_CHECK(cached_rows != nullptr);
  PB_ASSIGN_OR_RETURN(std::shared_ptr<const LsmClassMoments> moments,
                      moments_->Moments(cached_rows->ParamsKey(), training, view_classes, labels, accumulate,
                                        [&](const Sample& s) -> Result<std::vector<std::vector<float>>> {
                                          PB_ASSIGN_OR_RETURN(DescriptorPtr r, cached_rows->Extract(s, nullptr));
                                          return r->ToRows();
                                        }));
  return moments_->Basis(moments, scaler.min(), scaler.inv_range(), lsm_params_.pca_dims, cut,
                         [&] { return LinearSubspaceModel::ComputeBasis(*moments, scaler, lsm_params_.pca_dims, cut); });
}

std::vector<double> VoschClassifier::Score(const std::vector<float>& descriptor) const {
  const Eigen::VectorXd x = trained_.scaler.Apply(descriptor);
  return classifier_ == ClassifierKind::kLsm ? trained_.lsm.Similarities(x) : trained_.svm.Scores(x);
}

ClassificationResult VoschClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  if (trained_.labels.empty()) {
    result.status = InvalidInput(Name() + ": not trained (Train must succeed before Classify)");
    return result;
  }
  // "descriptor" = voxelisation (or its cache lookup) + histogram.
  Result<std::shared_ptr<const VoxelizedView>> view = [&]() {
    ScopedStageTimer timer(&result.times, "descriptor");
    return views_->Extract(sample, nullptr);
  }();
  if (!view.ok()) {
    result.status = view.status();
    return result;
  }
  std::vector<float> descriptor;
  {
    ScopedStageTimer timer(&result.times, "descriptor");
    descriptor = ComputeDescriptor(*view.value(), descriptor_, trained_.thresholds);
  }
  ScopedStageTimer timer(&result.times, "classify");
  const std::vector<double> scores = Score(descriptor);
  result.ranking.reserve(scores.size());
  for (size_t c = 0; c < scores.size(); ++c) {
    LabelScore s;
    s.label = trained_.labels[c];
    s.score = scores[c];
    result.ranking.push_back(std::move(s));
  }
  SortByScore(&result.ranking);
  return result;
}

}  // namespace perceptbench::p15
