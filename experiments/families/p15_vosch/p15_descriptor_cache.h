// Per-run descriptor cache of the p15 families (paper p15, Kanezaki et al.): every cloud's expensive
// per-view work is done once per run and reused across the methods of a plan, LSM and SVM, and the
// leave-one-out retrainings of Table II.
//
// What is cached (values are deterministic functions of their key, so results do not depend on the
// thread count or on which method asked first):
//  - the voxelised view (p15::VoxelizeView: normals, RSD r_min / r_max, surface types, voxel colours;
//    ~90% of a p15 descriptor's time), keyed by sample id + VoschFeatureParams;
//  - the descriptor rows a p15 training uses (whole view, or the 7 cm LSM subdivisions), keyed by
//    view key + descriptor + Otsu thresholds (+ block params): a leave-one-out fold whose thresholds
//    equal another fold's reuses its rows. Only the rows of the kMaxThresholdSets most recently new
//    threshold triples are kept (a fold with other thresholds needs new rows anyway). Memory: the
//    subdivision rows of Table II's 1512 views at 640 x 480 (~9k points) are roughly 1.2 GB per
//    descriptor and threshold set for C3-HLAC / ConVOSCH (estimated); the full Table II run peaks at
//    11.4 GB RSS (measured);
//  - PCL VFH histograms (ComputeVfh), keyed by sample id + VfhNnParams;
//  - the descriptor sets of p01's nearest-neighbour classifiers (p01_cvfh_nn, p01_vfh_nn, p01_esf_nn,
//    through P01NnClassifier::SetHistogramSource), keyed by sample id + method name + params.
// Key precondition: within one cache a sample id names one cloud (checked against the point count).
//
// CachedVoschClassifier trains and classifies exactly as the registered p15_* classifiers
// (methods/p15_vosch/vosch_classifier.cpp) through their precomputed-view hooks; pcl_vfh_nn and
// p01_*_nn are the registered classifiers themselves with a descriptor source that asks the cache
// (VfhNnClassifier::SetDescriptorSource, P01NnClassifier::SetHistogramSource). A test checks that
// rankings and scores are identical to the uncached methods'. The classify stage "descriptor" of a
// cached view is the lookup time, not the descriptor's cost (Table I, which times descriptors, does
// not use the cache).
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "methods/api/object_classifier.h"
#include "methods/baselines/vfh_nn/vfh_nn.h"
#include "methods/p15_vosch/vosch_classifier.h"

namespace perceptbench::experiments::p15 {

using perceptbench::p15::ColorThresholds;
using perceptbench::p15::DescriptorKind;
using perceptbench::p15::VoschFeatureParams;
using perceptbench::p15::VoxelizedView;

/// LSM training subdivisions (LsmParams' block fields).
struct BlockSpec {
  int block_voxels = 7;
  int block_stride_voxels = 2;
  int min_block_voxels = 1;
};

class DescriptorCache {
 public:
  using ViewPtr = std::shared_ptr<const VoxelizedView>;
  using RowsPtr = std::shared_ptr<const std::vector<std::vector<float>>>;
  using VectorPtr = std::shared_ptr<const std::vector<float>>;

  /// The voxelised view of `sample` (computed on first use; a failure is cached and returned again).
  /// `method` names the caller in error messages (as VoxelizeView's).
  Result<ViewPtr> View(const Sample& sample, const VoschFeatureParams& features, const std::string& method);
  /// The descriptor rows of a training view: the subdivisions of `blocks` (none -> the whole-view
  /// descriptor, as VoschClassifier's LSM training), or, with blocks == nullptr, the whole view.
  Result<RowsPtr> TrainingRows(const Sample& sample, const VoschFeatureParams& features, DescriptorKind kind,
                               const ColorThresholds& thresholds, const BlockSpec* blocks, const std::string& method);
  /// The same, with the rows made by `make` from the view (e.g. VoschClassifier::TrainingRows) and
  /// cached under `rows_key` (which must name everything `make` depends on besides the view and the
  /// thresholds).
  Result<RowsPtr> TrainingRows(const Sample& sample, const VoschFeatureParams& features, const std::string& rows_key,
                               const ColorThresholds& thresholds,
                               const std::function<std::vector<std::vector<float>>(const VoxelizedView&)>& make,
                               const std::string& method);
  /// PCL VFH of `sample` (ComputeVfh; failures cached).
  Result<VectorPtr> Vfh(const Sample& sample, const VfhNnParams& params);
  /// A classifier's descriptor set of `sample` (rows), made by `make` on first use and cached under
  /// sample id + `key`; `key` must name everything `make` depends on besides the sample. Failures cached.
  Result<RowsPtr> Histograms(const Sample& sample, const std::string& key,
                             const std::function<Result<std::vector<std::vector<float>>>()>& make);

  /// Computes the missing views of `samples` under each of `features` on `threads` threads.
  void Prefetch(const std::vector<LabeledSample>& samples, const std::vector<VoschFeatureParams>& features,
                int threads);

  /// Lookups answered from the cache / computed.
  size_t hits() const { return hits_; }
  size_t misses() const { return misses_; }

 private:
  template <class T>
  struct Slot {
    std::mutex mutex;
    bool done = false;
    Status status;
    std::shared_ptr<const T> value;
    size_t points = 0;  // the cloud's point count, to check the id precondition
  };
  template <class T>
  using SlotMap = std::map<std::string, std::shared_ptr<Slot<T>>>;

  // The slot of `key` (created empty), then computes it once with `make` under the slot's lock.
  template <class T, class Make>
  Result<std::shared_ptr<const T>> GetOrMake(SlotMap<T>* map, const std::string& key, const Sample& sample,
                                             Make make);

  static constexpr size_t kMaxThresholdSets = 2;
  std::mutex mutex_;  // guards the maps (not their slots) and threshold_sets_
  std::vector<std::string> threshold_sets_;  // distinct threshold keys of rows_, oldest first
  SlotMap<VoxelizedView> views_;
  SlotMap<std::vector<std::vector<float>>> rows_;
  SlotMap<std::vector<float>> vfh_;
  SlotMap<std::vector<std::vector<float>>> histograms_;
  std::atomic<size_t> hits_{0}, misses_{0};
};

/// VoschClassifier (p15_<descriptor>_<lsm|svm>) trained and queried through its precomputed-view hooks
/// (TrainOnViews, ClassifyView, TrainingRows), with the views and training rows from `cache`.
class CachedVoschClassifier final : public ObjectClassifier {
 public:
  /// `name`: one of the eight p15 names; `params`: JSON as for the registered factory. Errors: an
  /// unknown name or bad params (as the factory's).
  static Result<std::unique_ptr<ObjectClassifier>> Create(const std::string& name, const nlohmann::json& params,
                                                          std::shared_ptr<DescriptorCache> cache);

  std::string Name() const override { return inner_->Name(); }
  nlohmann::json ParamsJson() const override { return inner_->ParamsJson(); }
  Status Train(const std::vector<LabeledSample>& training) override;
  ClassificationResult Classify(const Sample& sample) const override;

  const VoschFeatureParams& features() const;

 private:
  CachedVoschClassifier() = default;
  std::unique_ptr<perceptbench::p15::VoschClassifier> inner_;
  std::string rows_key_;  // descriptor + classifier (+ LSM blocks): what TrainingRows depends on
  std::shared_ptr<DescriptorCache> cache_;
};

/// Whether `name` has a cached variant (the eight p15 classifiers, pcl_vfh_nn and p01_*_nn).
bool HasCachedVariant(const std::string& name);

/// The classifier of `entry`: its cached variant when `cache` is non-null and one exists, else the
/// registered method (CreateMethod).
Result<std::unique_ptr<ObjectClassifier>> CreateMethod(const MethodEntry& entry, const Registries& registries,
                                                       const std::shared_ptr<DescriptorCache>& cache);

/// The feature params of every p15 entry of `methods` (deduplicated), for DescriptorCache::Prefetch.
std::vector<VoschFeatureParams> FeatureParamsOf(const std::vector<MethodEntry>& methods);

}  // namespace perceptbench::experiments::p15
