#include "experiments/families/p15_vosch/p15_descriptor_cache.h"

#include <algorithm>
#include <thread>

#include "datasets/core/check.h"
#include "methods/api/label_ranking.h"
#include "methods/api/params.h"
#include "methods/p01_cvfh/p01_classifier.h"

namespace perceptbench::experiments::p15 {

namespace vp = perceptbench::p15;

namespace {

std::string FeatureKey(const VoschFeatureParams& f) { return params::ToJson(f).dump(); }

std::string ThresholdKey(const ColorThresholds& t) {
  return std::to_string(t.rgb[0]) + "," + std::to_string(t.rgb[1]) + "," + std::to_string(t.rgb[2]);
}

size_t PointCount(const Sample& s) { return s.cloud ? s.cloud->size() : 0; }

// p01's registered nearest-neighbour classifiers (methods/p01_cvfh/p01_classifier.h).
bool IsP01NnName(const std::string& name) {
  return name == "p01_cvfh_nn" || name == "p01_vfh_nn" || name == "p01_esf_nn";
}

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
  std::string rows_key = vp::DescriptorName(kind);
  if (blocks) {
    rows_key += "\nblocks=" + std::to_string(blocks->block_voxels) + "," +
                std::to_string(blocks->block_stride_voxels) + "," + std::to_string(blocks->min_block_voxels);
  }
  return TrainingRows(sample, features, rows_key, thresholds, [&](const VoxelizedView& view) {
    std::vector<std::vector<float>> rows;
    if (blocks) {
      rows = vp::SubdivisionDescriptors(view, kind, thresholds, blocks->block_voxels, blocks->block_stride_voxels,
                                        blocks->min_block_voxels);
    }
    if (rows.empty()) rows.push_back(vp::ComputeDescriptor(view, kind, thresholds));
    return rows;
  }, method);
}

Result<DescriptorCache::RowsPtr> DescriptorCache::TrainingRows(
    const Sample& sample, const VoschFeatureParams& features, const std::string& rows_key,
    const ColorThresholds& thresholds, const std::function<std::vector<std::vector<float>>(const VoxelizedView&)>& make,
    const std::string& method) {
  // Keys: id \n features \n rows_key \n thresholds (the eviction below matches the last line).
  const std::string key = sample.id + "\n" + FeatureKey(features) + "\n" + rows_key + "\n" + ThresholdKey(thresholds);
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
          const std::string& k = it->first;
          const bool match = k.size() >= old.size() && k.compare(k.size() - old.size(), old.size(), old) == 0;
          it = match ? rows_.erase(it) : std::next(it);
        }
      }
    }
  }
  return GetOrMake(&rows_, key, sample, [&]() -> Result<std::vector<std::vector<float>>> { return make(*view); });
}

Result<DescriptorCache::VectorPtr> DescriptorCache::Vfh(const Sample& sample, const VfhNnParams& params) {
  return GetOrMake(&vfh_, sample.id + "\n" + params::ToJson(params).dump(), sample,
                   [&]() { return ComputeVfh(sample, params, nullptr); });
}

Result<DescriptorCache::RowsPtr> DescriptorCache::Histograms(
    const Sample& sample, const std::string& key, const std::function<Result<std::vector<std::vector<float>>>()>& make) {
  return GetOrMake(&histograms_, sample.id + "\n" + key, sample, make);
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
  return name == VfhNnClassifier::kName || IsP01NnName(name) || ParseP15Name(name, &k, &c);
}

Result<std::unique_ptr<ObjectClassifier>> CachedVoschClassifier::Create(const std::string& name,
                                                                        const nlohmann::json& params_json,
                                                                        std::shared_ptr<DescriptorCache> cache) {
  PB_CHECK(cache != nullptr);
  DescriptorKind kind;
  vp::ClassifierKind classifier;
  if (!ParseP15Name(name, &kind, &classifier)) {
    return InvalidInput("descriptor cache: \"" + name + "\" is not a p15 classifier");
  }
  // The registered factories resolve defaults and validate.
  auto made = classifier == vp::ClassifierKind::kLsm ? vp::VoschClassifier::CreateLsm(kind, params_json)
                                                      : vp::VoschClassifier::CreateSvm(kind, params_json);
  if (!made.ok()) return made.status();
  std::unique_ptr<CachedVoschClassifier> c(new CachedVoschClassifier());
  c->inner_.reset(static_cast<vp::VoschClassifier*>(made.value().release()));
  // What VoschClassifier::TrainingRows depends on besides the view and the thresholds.
  c->rows_key_ = name;
  if (classifier == vp::ClassifierKind::kLsm) {
    vp::LsmParams lsm;
    PB_RETURN_IF_ERROR(params::UpdateFromJson(c->inner_->ParamsJson(), &lsm));
    c->rows_key_ = vp::DescriptorName(kind) + "\nblocks=" + std::to_string(lsm.block_voxels) + "," +
                   std::to_string(lsm.block_stride_voxels) + "," + std::to_string(lsm.min_block_voxels);
  } else {
    c->rows_key_ = vp::DescriptorName(kind);  // the whole view
  }
  c->cache_ = std::move(cache);
  return std::unique_ptr<ObjectClassifier>(std::move(c));
}

const VoschFeatureParams& CachedVoschClassifier::features() const { return inner_->feature_params(); }

Status CachedVoschClassifier::Train(const std::vector<LabeledSample>& training) {
  const std::string name = Name();
  if (training.empty()) return InvalidInput(name + ": no training samples");
  std::vector<DescriptorCache::ViewPtr> views;
  std::vector<const VoxelizedView*> pointers;
  views.reserve(training.size());
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    const std::string context = name + ": training sample " + std::to_string(i) + " of " +
                                std::to_string(training.size()) + " (\"" + s.sample.id + "\", label \"" + s.label +
                                "\")";
    if (s.label.empty()) return InvalidInput(context + ": empty label");
    auto view = cache_->View(s.sample, features(), name);
    if (!view.ok()) return Status(view.status().code(), context + ": " + view.status().message());
    views.push_back(std::move(view).value());
    pointers.push_back(views.back().get());
  }
  const vp::VoschClassifier& inner = *inner_;
  return inner_->TrainOnViews(training, pointers, [&](size_t i, const ColorThresholds& thresholds)
                                                      -> Result<std::vector<std::vector<float>>> {
    PB_ASSIGN_OR_RETURN(DescriptorCache::RowsPtr rows,
                        cache_->TrainingRows(training[i].sample, features(), rows_key_, thresholds,
                                             [&](const VoxelizedView& view) { return inner.TrainingRows(view, thresholds); },
                                             inner.Name()));
    return *rows;
  });
}

ClassificationResult CachedVoschClassifier::Classify(const Sample& sample) const {
  StageTimes lookup;
  Result<DescriptorCache::ViewPtr> view = [&]() {
    ScopedStageTimer timer(&lookup, "descriptor");
    return cache_->View(sample, features(), Name());
  }();
  if (!view.ok()) {
    ClassificationResult result;
    result.status = view.status();
    result.times = lookup;
    return result;
  }
  ClassificationResult result = inner_->ClassifyView(**view);
  result.times.Merge(lookup);
  return result;
}

// ---------------------------------------------------------------------------------------------------

Result<std::unique_ptr<ObjectClassifier>> CreateMethod(const MethodEntry& entry, const Registries& registries,
                                                       const std::shared_ptr<DescriptorCache>& cache) {
  if (cache && HasCachedVariant(entry.name)) {
    // pcl_vfh_nn and p01_*_nn: the registered classifier itself, with its descriptors served by the cache.
    if (entry.name == VfhNnClassifier::kName) {
      PB_ASSIGN_OR_RETURN(std::unique_ptr<ObjectClassifier> made, CreateMethod(entry, registries));
      auto* nn = dynamic_cast<VfhNnClassifier*>(made.get());
      PB_CHECK(nn != nullptr) << entry.name << " is not a VfhNnClassifier";
      std::shared_ptr<DescriptorCache> shared = cache;
      const VfhNnParams params = nn->params();
      nn->SetDescriptorSource([shared, params](const Sample& sample, StageTimes*) { return shared->Vfh(sample, params); });
      return made;
    }
    if (IsP01NnName(entry.name)) {
      PB_ASSIGN_OR_RETURN(std::unique_ptr<ObjectClassifier> made, CreateMethod(entry, registries));
      auto* nn = dynamic_cast<perceptbench::p01::P01NnClassifier*>(made.get());
      PB_CHECK(nn != nullptr) << entry.name << " is not a P01NnClassifier";
      const std::string key = nn->HistogramsKey();
      std::shared_ptr<DescriptorCache> shared = cache;
      nn->SetHistogramSource([shared, key, nn](const Sample& sample, StageTimes* times) {
        return shared->Histograms(sample, key, [&]() { return nn->ComputeHistograms(sample, times); });
      });
      return made;
    }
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
