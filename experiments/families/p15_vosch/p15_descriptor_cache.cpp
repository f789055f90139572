#include "experiments/families/p15_vosch/p15_descriptor_cache.h"

#include <algorithm>
#include <thread>

#include "datasets/core/check.h"
#include "methods/api/params.h"

namespace perceptbench::experiments::p15 {

namespace vp = perceptbench::p15;

namespace {

std::string FeatureKey(const VoschFeatureParams& f) { return params::ToJson(f).dump(); }

std::string ThresholdKey(const ColorThresholds& t) {
  return std::to_string(t.rgb[0]) + "," + std::to_string(t.rgb[1]) + "," + std::to_string(t.rgb[2]);
}

size_t PointCount(const Sample& s) { return s.cloud ? s.cloud->size() : 0; }

}  // namespace

// ---------------------------------------------------------------------------------------------------
// DescriptorCache

template <class T, class Make>
Result<std::shared_ptr<const T>> DescriptorCache::GetOrMake(SlotMap<T>* map, const std::string& key,
                                                            const Sample& sample, Make make) {
  std::shared_ptr<Slot<T>> slot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& entry = (*map)[key];
    if (!entry) entry = std::make_shared<Slot<T>>();
    slot = entry;
  }
  std::lock_guard<std::mutex> lock(slot->mutex);
  if (slot->done) {
    ++hits_;
    PB_CHECK(slot->points == PointCount(sample))
        << "descriptor cache: sample id \"" << sample.id << "\" names two clouds (" << slot->points << " and "
        << PointCount(sample) << " points)";
  } else {
    ++misses_;
    slot->done = true;
    slot->points = PointCount(sample);
    Result<T> made = make();
    if (made.ok()) {
      slot->value = std::make_shared<const T>(std::move(made).value());
    } else {
      slot->status = made.status();
    }
  }
  if (!slot->status.ok()) return slot->status;
  return slot->value;
}

Result<DescriptorCache::ViewPtr> DescriptorCache::View(const Sample& sample, const VoschFeatureParams& features,
                                                       const std::string& method) {
  // The method name is part of the key only through its messages: the view itself does not depend on
  // it, so errors name the first caller (a failed view fails every p15 method alike).
  return GetOrMake(&views_, sample.id + "\n" + FeatureKey(features), sample,
                   [&]() { return vp::VoxelizeView(sample, features, method, nullptr); });
}

Result<DescriptorCache::RowsPtr> DescriptorCache::TrainingRows(const Sample& sample,
                                                               const VoschFeatureParams& features,
                                                               DescriptorKind kind, const ColorThresholds& thresholds,
                                                               const BlockSpec* blocks, const std::string& method) {
  std::string key = sample.id + "\n" + FeatureKey(features) + "\n" + vp::DescriptorName(kind) + "\n" +
                    ThresholdKey(thresholds);
  if (blocks) {
    key += "\nblocks=" + std::to_string(blocks->block_voxels) + "," + std::to_string(blocks->block_stride_voxels) +
           "," + std::to_string(blocks->min_block_voxels);
  }
  // The view first (outside the rows slot, so two rows of one view do not voxelise twice).
  PB_ASSIGN_OR_RETURN(ViewPtr view, View(sample, features, method));
  {
    // Evict the rows of the oldest threshold set when a new one arrives (see the header). Slots in
    // use stay alive through their shared_ptr.
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string t = ThresholdKey(thresholds);
    if (std::find(threshold_sets_.begin(), threshold_sets_.end(), t) == threshold_sets_.end()) {
      threshold_sets_.push_back(t);
      if (threshold_sets_.size() > kMaxThresholdSets) {
        const std::string old = "\n" + threshold_sets_.front();
        threshold_sets_.erase(threshold_sets_.begin());
        for (auto it = rows_.begin(); it != rows_.end();) {
          // Keys: id \n features \n kind \n thresholds [\n blocks]
          const std::string& k = it->first;
          const size_t pos = k.find(old);
          const bool match = pos != std::string::npos &&
                             (pos + old.size() == k.size() || k.compare(pos + old.size(), 1, "\n") == 0);
          it = match ? rows_.erase(it) : std::next(it);
        }
      }
    }
  }
  return GetOrMake(&rows_, key, sample, [&]() -> Result<std::vector<std::vector<float>>> {
    std::vector<std::vector<float>> rows;
    if (blocks) {
      rows = vp::SubdivisionDescriptors(*view, kind, thresholds, blocks->block_voxels, blocks->block_stride_voxels,
                                        blocks->min_block_voxels);
    }
    if (rows.empty()) rows.push_back(vp::ComputeDescriptor(*view, kind, thresholds));
    return rows;
  });
}

Result<DescriptorCache::VectorPtr> DescriptorCache::Vfh(const Sample& sample, const VfhNnParams& params) {
  return GetOrMake(&vfh_, sample.id + "\n" + params::ToJson(params).dump(), sample,
                   [&]() { return ComputeVfh(sample, params, nullptr); });
}

void DescriptorCache::Prefetch(const std::vector<LabeledSample>& samples,
                               const std::vector<VoschFeatureParams>& features, int threads) {
  if (samples.empty() || features.empty()) return;
  const size_t total = samples.size() * features.size();
  std::atomic<size_t> next{0};
  auto work = [&]() {
    for (size_t k = next++; k < total; k = next++) {
      (void)View(samples[k % samples.size()].sample, features[k / samples.size()], "p15 descriptor cache");
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

// ---------------------------------------------------------------------------------------------------
// CachedVoschClassifier

namespace {

bool ParseP15Name(const std::string& name, DescriptorKind* kind, vp::ClassifierKind* classifier) {
  for (const auto& [k, unused] : EnumNames(DescriptorKind{})) {
    (void)unused;
    for (vp::ClassifierKind c : {vp::ClassifierKind::kLsm, vp::ClassifierKind::kSvm}) {
      if (vp::MethodName(k, c) == name) {
        *kind = k;
        *classifier = c;
        return true;
      }
    }
  }
  return false;
}

}  // namespace

bool HasCachedVariant(const std::string& name) {
  DescriptorKind k;
  vp::ClassifierKind c;
  return name == VfhNnClassifier::kName || ParseP15Name(name, &k, &c);
}

Result<std::unique_ptr<ObjectClassifier>> CachedVoschClassifier::Create(const std::string& name,
                                                                        const nlohmann::json& params_json,
                                                                        std::shared_ptr<DescriptorCache> cache) {
  PB_CHECK(cache != nullptr);
  std::unique_ptr<CachedVoschClassifier> c(new CachedVoschClassifier());
  if (!ParseP15Name(name, &c->descriptor_, &c->classifier_)) {
    return InvalidInput("descriptor cache: \"" + name + "\" is not a p15 classifier");
  }
  // The registered factory resolves defaults and validates; its resolved params are ours.
  auto made = c->classifier_ == vp::ClassifierKind::kLsm ? vp::VoschClassifier::CreateLsm(c->descriptor_, params_json)
                                                          : vp::VoschClassifier::CreateSvm(c->descriptor_, params_json);
  if (!made.ok()) return made.status();
  c->params_json_ = (*made)->ParamsJson();
  if (c->classifier_ == vp::ClassifierKind::kLsm) {
    PB_RETURN_IF_ERROR(params::UpdateFromJson(c->params_json_, &c->lsm_));
  } else {
    PB_RETURN_IF_ERROR(params::UpdateFromJson(c->params_json_, &c->svm_));
  }
  c->cache_ = std::move(cache);
  return std::unique_ptr<ObjectClassifier>(std::move(c));
}

const VoschFeatureParams& CachedVoschClassifier::features() const {
  return classifier_ == vp::ClassifierKind::kLsm ? lsm_.features : svm_.features;
}

// Mirrors VoschClassifier::Train (methods/p15_vosch/vosch_classifier.cpp) step by step.
Status CachedVoschClassifier::Train(const std::vector<LabeledSample>& training) {
  const std::string name = Name();
  if (training.empty()) return InvalidInput(name + ": no training samples");
  std::vector<DescriptorCache::ViewPtr> views;
  views.reserve(training.size());
  std::map<std::string, int> label_index;
  auto context = [&](size_t i) {
    const LabeledSample& s = training[i];
    return name + ": training sample " + std::to_string(i) + " of " + std::to_string(training.size()) + " (\"" +
           s.sample.id + "\", label \"" + s.label + "\")";
  };
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    if (s.label.empty()) return InvalidInput(context(i) + ": empty label");
    auto view = cache_->View(s.sample, features(), name);
    if (!view.ok()) return Status(view.status().code(), context(i) + ": " + view.status().message());
    views.push_back(std::move(view).value());
    label_index.emplace(s.label, 0);
  }
  Trained next;
  for (auto& [label, index] : label_index) {
    index = static_cast<int>(next.labels.size());
    next.labels.push_back(label);
  }
  std::array<vp::ChannelHistogram, 3> hist{};
  for (const auto& v : views) vp::AccumulateColorHistogram(*v, &hist);
  for (int c = 0; c < 3; ++c) next.thresholds.rgb[c] = vp::OtsuThreshold(hist[c]);

  const bool lsm = classifier_ == vp::ClassifierKind::kLsm;
  const BlockSpec blocks{lsm_.block_voxels, lsm_.block_stride_voxels, lsm_.min_block_voxels};
  std::vector<std::vector<float>> rows;
  std::vector<int> classes;
  for (size_t i = 0; i < training.size(); ++i) {
    const int cls = label_index.at(training[i].label);
    auto r = cache_->TrainingRows(training[i].sample, features(), descriptor_, next.thresholds, lsm ? &blocks : nullptr,
                                  name);
    if (!r.ok()) return Status(r.status().code(), context(i) + ": " + r.status().message());
    for (const auto& row : **r) {
      rows.push_back(row);
      classes.push_back(cls);
    }
  }
  views.clear();
  const vp::FeatureScaling scaling = lsm ? lsm_.scaling : svm_.scaling;
  if (scaling == vp::FeatureScaling::kMinMax) {
    next.scaler.Fit(rows);
  } else {
    next.scaler.SetIdentity(vp::DescriptorBins(descriptor_));
  }
  const int num_classes = static_cast<int>(next.labels.size());
  if (lsm) {
    const Status s = next.lsm.Train(rows, classes, num_classes, next.scaler, lsm_.pca_dims, lsm_.subspace_dims);
    if (!s.ok()) return s.WithContext(name);
  } else {
    vp::RbfSvmModel::Options options;
    options.gamma = svm_.gamma;
    options.cost = svm_.cost;
    options.max_iterations = svm_.max_iterations;
    options.epsilon = svm_.epsilon;
    const Status s = next.svm.Train(rows, classes, num_classes, next.scaler, options);
    if (!s.ok()) return s.WithContext(name);
  }
  trained_ = std::move(next);
  return Status::Ok();
}

// Mirrors VoschClassifier::Classify.
ClassificationResult CachedVoschClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  const std::string name = Name();
  if (trained_.labels.empty()) {
    result.status = InvalidInput(name + ": not trained (Train must succeed before Classify)");
    return result;
  }
  std::vector<float> descriptor;
  {
    ScopedStageTimer timer(&result.times, "descriptor");
    auto view = cache_->View(sample, features(), name);
    if (!view.ok()) {
      result.status = view.status();
      return result;
    }
    descriptor = vp::ComputeDescriptor(**view, descriptor_, trained_.thresholds);
  }
  ScopedStageTimer timer(&result.times, "classify");
  const Eigen::VectorXd x = trained_.scaler.Apply(descriptor);
  const std::vector<double> scores =
      classifier_ == vp::ClassifierKind::kLsm ? trained_.lsm.Similarities(x) : trained_.svm.Scores(x);
  result.ranking.reserve(scores.size());
  for (size_t c = 0; c < scores.size(); ++c) {
    LabelScore s;
    s.label = trained_.labels[c];
    s.score = scores[c];
    result.ranking.push_back(std::move(s));
  }
  std::stable_sort(result.ranking.begin(), result.ranking.end(), [](const LabelScore& a, const LabelScore& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.label < b.label;
  });
  return result;
}

// ---------------------------------------------------------------------------------------------------
// CachedVfhNnClassifier

Result<std::unique_ptr<ObjectClassifier>> CachedVfhNnClassifier::Create(const nlohmann::json& params_json,
                                                                        std::shared_ptr<DescriptorCache> cache) {
  PB_CHECK(cache != nullptr);
  PB_ASSIGN_OR_RETURN(const VfhNnParams p, params::FromJson<VfhNnParams>(params_json));
  std::unique_ptr<CachedVfhNnClassifier> c(new CachedVfhNnClassifier());
  c->params_ = p;
  c->cache_ = std::move(cache);
  return std::unique_ptr<ObjectClassifier>(std::move(c));
}

nlohmann::json CachedVfhNnClassifier::ParamsJson() const { return params::ToJson(params_); }

// Mirrors VfhNnClassifier::Train (methods/baselines/vfh_nn/vfh_nn.cpp).
Status CachedVfhNnClassifier::Train(const std::vector<LabeledSample>& training) {
  const std::string name = VfhNnClassifier::kName;
  if (training.empty()) return InvalidInput(name + ": no training samples");
  std::vector<Entry> database;
  database.reserve(training.size());
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    const std::string context = name + ": training sample " + std::to_string(i) + " of " +
                                std::to_string(training.size()) + " (\"" + s.sample.id + "\", label \"" + s.label +
                                "\")";
    if (s.label.empty()) return InvalidInput(context + ": empty label");
    auto descriptor = cache_->Vfh(s.sample, params_);
    if (!descriptor.ok()) return Status(descriptor.status().code(), context + ": " + descriptor.status().message());
    database.push_back(Entry{s.sample.id, s.label, std::move(descriptor).value()});
  }
  database_ = std::move(database);
  return Status::Ok();
}

// Mirrors VfhNnClassifier::Classify.
ClassificationResult CachedVfhNnClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  if (database_.empty()) {
    result.status = InvalidInput(std::string(VfhNnClassifier::kName) + ": not trained (Train must succeed before Classify)");
    return result;
  }
  DescriptorCache::VectorPtr descriptor;
  {
    ScopedStageTimer timer(&result.times, "descriptor");
    auto d = cache_->Vfh(sample, params_);
    if (!d.ok()) {
      result.status = d.status();
      return result;
    }
    descriptor = std::move(d).value();
  }
  ScopedStageTimer timer(&result.times, "search");
  std::map<std::string, std::pair<double, const Entry*>> best;
  for (const Entry& entry : database_) {
    const double d = HistogramDistance(params_.metric, *descriptor, *entry.descriptor);
    auto it = best.find(entry.label);
    if (it == best.end()) {
      best.emplace(entry.label, std::make_pair(d, &entry));
    } else if (d < it->second.first) {
      it->second = {d, &entry};
    }
  }
  result.ranking.reserve(best.size());
  for (const auto& [label, match] : best) {
    LabelScore score;
    score.label = label;
    score.distance = match.first;
    score.score = -match.first;
    score.nearest_id = match.second->id;
    result.ranking.push_back(std::move(score));
  }
  std::stable_sort(result.ranking.begin(), result.ranking.end(), [](const LabelScore& a, const LabelScore& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.label < b.label;
  });
  return result;
}

// ---------------------------------------------------------------------------------------------------

Result<std::unique_ptr<ObjectClassifier>> CreateMethod(const MethodEntry& entry, const Registries& registries,
                                                       const std::shared_ptr<DescriptorCache>& cache) {
  if (cache && HasCachedVariant(entry.name)) {
    if (entry.name == VfhNnClassifier::kName) return CachedVfhNnClassifier::Create(entry.params, cache);
    return CachedVoschClassifier::Create(entry.name, entry.params, cache);
  }
  return CreateMethod(entry, registries);
}

std::vector<VoschFeatureParams> FeatureParamsOf(const std::vector<MethodEntry>& methods) {
  std::vector<VoschFeatureParams> out;
  std::vector<std::string> keys;
  for (const auto& m : methods) {
    DescriptorKind k;
    vp::ClassifierKind c;
    if (!ParseP15Name(m.name, &k, &c)) continue;
    auto made = CachedVoschClassifier::Create(m.name, m.params, std::make_shared<DescriptorCache>());
    if (!made.ok()) continue;
    const auto& f = static_cast<const CachedVoschClassifier&>(**made).features();
    const std::string key = FeatureKey(f);
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    keys.push_back(key);
    out.push_back(f);
  }
  return out;
}

}  // namespace perceptbench::experiments::p15
