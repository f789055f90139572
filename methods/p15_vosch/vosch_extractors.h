// p15's per-view work as extractors (methods/api/descriptor.h), so that a per-run extraction cache
// (methods/api/extraction_cache.h) can share it across the eight p15 classifiers, LSM and SVM, and
// leave-one-out retrainings:
//  - the voxelised view (VoxelizeView: normals, RSD r_min / r_max, surface types, voxel colours;
//    ~90% of a p15 descriptor's time), shared by every descriptor kind;
//  - the descriptor rows one training view contributes under the training set's Otsu colour
//    thresholds (Sec. IV-A): the 7 cm subdivisions for LSM (Sec. V-A), the whole view for SVM (V-B).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/descriptor.h"
#include "methods/p15_vosch/vosch_descriptor.h"

namespace perceptbench::p15 {

/// Approximate heap footprint of a voxelised view, bytes (the extraction cache's memory bound).
size_t ApproxBytes(const VoxelizedView& view);

/// VoxelizeView as an extractor. Name "p15_voxelized_view"; ParamsKey: the feature params' JSON.
class VoxelViewExtractor final : public Extractor<VoxelizedView> {
 public:
  /// `method` names the caller in error messages (as VoxelizeView's). REQUIRES features valid (checked).
  VoxelViewExtractor(const VoschFeatureParams& features, std::string method);
  std::string Name() const override { return "p15_voxelized_view"; }
  std::string ParamsKey() const override;
  /// VoxelizeView(sample, features, method, times).
  Result<std::shared_ptr<const VoxelizedView>> Extract(const Sample& sample, StageTimes* times) const override;
  const VoschFeatureParams& features() const { return features_; }

 private:
  VoschFeatureParams features_;
  std::string method_;
};

/// LSM training subdivisions (LsmParams' block fields, Sec. V-A).
struct BlockSpec {
  int block_voxels = 7;
  int block_stride_voxels = 2;
  int min_block_voxels = 1;
};

/// The descriptor rows of one training view under `thresholds`: with `blocks`, the subdivision
/// descriptors (SubdivisionDescriptors) or, when no block has min_block_voxels, the whole view; without,
/// the whole view (ComputeDescriptor). Name "p15_training_rows"; ParamsKey: the view extractor's name
/// and params, the descriptor kind, the thresholds and the blocks.
class TrainingRowsExtractor final : public DescriptorExtractor {
 public:
  /// REQUIRES: views non-null (checked).
  TrainingRowsExtractor(std::shared_ptr<const Extractor<VoxelizedView>> views, DescriptorKind kind,
                        const ColorThresholds& thresholds, const BlockSpec* blocks);
  std::string Name() const override { return "p15_training_rows"; }
  std::string ParamsKey() const override;
  /// The rows of the sample's view (from the view extractor; its errors). No stages recorded.
  Result<DescriptorPtr> Extract(const Sample& sample, StageTimes* times) const override;
  /// The rows of an already voxelised view (what Extract returns, as vectors).
  std::vector<std::vector<float>> RowsOf(const VoxelizedView& view) const;

 private:
  std::shared_ptr<const Extractor<VoxelizedView>> views_;
  DescriptorKind kind_;
  ColorThresholds thresholds_;
  bool subdivide_ = false;
  BlockSpec blocks_;
};

}  // namespace perceptbench::p15
