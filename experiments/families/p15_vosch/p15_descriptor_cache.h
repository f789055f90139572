// Per-run descriptor cache of the p15 families (paper p15, Kanezaki et al.): every cloud's expensive
// per-view work is done once per run and reused across the methods of a plan, LSM and SVM, and the
// leave-one-out retrainings of Table II.
//
// It is the generic ExtractionCache (methods/api/extraction_cache.h) handed to every method that
// takes its descriptors through extractors (ExtractionCacheUser: the eight p15_*, pcl_vfh_nn and
// p01_*_nn); the family does not know what a method extracts. What ends up cached:
//  - p15's voxelised views (VoxelViewExtractor: normals, RSD r_min / r_max, surface types, voxel
//    colours; ~90% of a p15 descriptor's time), keyed by sample id + feature params, shared by all
//    p15 methods;
//  - the descriptor rows a p15 training uses (TrainingRowsExtractor: whole view, or the 7 cm LSM
//    subdivisions) under the training set's Otsu thresholds: a leave-one-out fold whose thresholds
//    equal another fold's reuses its rows;
//  - PCL VFH histograms (VfhExtractor) and p01's descriptor sets (P01DescriptorExtractor).
//
// Memory: bounded by kMaxBytes (least recently used values go first; extraction_cache.h). Rows of an
// older threshold set are the least recently used once the folds move on, so they are what the bound
// drops. Sizes: the subdivision rows of Table II's 1512 views at 640 x 480 (~9k points) are roughly
// 1.2 GB per descriptor and threshold set for C3-HLAC / ConVOSCH (estimated); views are ~0.2 MB each.
// Key precondition: within one cache a sample id names one cloud (checked against the point count).
//
// Tests check that rankings and scores are identical to the uncached methods'. The classify stage
// "descriptor" of a cached view is the lookup time, not the descriptor's cost (Table I, which times
// descriptors, does not use the cache).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "methods/api/extraction_cache.h"
#include "methods/api/object_classifier.h"
#include "methods/p15_vosch/vosch_extractors.h"

namespace perceptbench::experiments::p15 {

using perceptbench::p15::BlockSpec;
using perceptbench::p15::ColorThresholds;
using perceptbench::p15::DescriptorKind;
using perceptbench::p15::VoschFeatureParams;
using perceptbench::p15::VoxelizedView;

class DescriptorCache {
 public:
  /// Bound on the cached bytes: 8 GiB (a choice: above one threshold set's rows of every Table II
  /// descriptor plus the views, so concurrent folds do not recompute each other's rows).
  static constexpr size_t kMaxBytes = size_t{8} << 30;

  DescriptorCache() : DescriptorCache(kMaxBytes) {}
  explicit DescriptorCache(size_t max_bytes);

  using ViewPtr = std::shared_ptr<const VoxelizedView>;
  using RowsPtr = DescriptorPtr;

  /// The voxelised view of `sample` (as p15 classifiers take it; a failure is cached and returned
  /// again). `method` names the caller in error messages (as VoxelizeView's).
  Result<ViewPtr> View(const Sample& sample, const VoschFeatureParams& features, const std::string& method);
  /// The descriptor rows of a training view under `thresholds` (as p15 classifiers take them): the
  /// subdivisions of `blocks` (none -> the whole-view descriptor), or, with blocks == nullptr, the
  /// whole view.
  Result<RowsPtr> TrainingRows(const Sample& sample, const VoschFeatureParams& features, DescriptorKind kind,
                               const ColorThresholds& thresholds, const BlockSpec* blocks, const std::string& method);

  /// Computes the missing views of `samples` under each of `features` on up to `threads` threads (the
  /// caller's and extras the run's ThreadBudget grants). On a stop request (`stop`) it ends after the
  /// views in flight and returns Stopped().
  Status Prefetch(const std::vector<LabeledSample>& samples, const std::vector<VoschFeatureParams>& features,
                  int threads, const StopToken& stop = StopToken());

  /// The cache handed to the methods.
  const std::shared_ptr<ExtractionCache>& extraction_cache() const { return cache_; }
  /// Lookups answered from the cache / computed (views, rows and descriptors together).
  size_t hits() const { return cache_->hits(); }
  size_t misses() const { return cache_->misses(); }

 private:
  std::shared_ptr<ExtractionCache> cache_;
};

/// The kit::MethodsFromSpecs decorator that hands `cache` to every method that takes its descriptors
/// through extractors (ExtractionCacheUser); none (no decoration) when `cache` is null.
DecorateMethod HandCache(std::shared_ptr<DescriptorCache> cache);

/// The feature params of every p15 entry of `methods` (deduplicated), for DescriptorCache::Prefetch.
std::vector<VoschFeatureParams> FeatureParamsOf(const std::vector<MethodEntry>& methods);

}  // namespace perceptbench::experiments::p15
