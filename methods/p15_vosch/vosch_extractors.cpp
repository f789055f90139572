// VoxelViewExtractor and TrainingRowsExtractor (vosch_extractors.h).
#include "methods/p15_vosch/vosch_extractors.h"

#include <nlohmann/json.hpp>
#include <utility>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"

namespace perceptbench::p15 {

size_t ApproxBytes(const VoxelizedView& view) {
  size_t lookup_cells = 0;
  if (view.size() > 0) {
    lookup_cells = 1;
    for (int a = 0; a < 3; ++a) lookup_cells *= size_t(view.max_index()[a] - view.min_index()[a] + 1);
  }
  return sizeof(VoxelizedView) + view.voxels().capacity() * sizeof(Voxel) + lookup_cells * sizeof(int);
}

VoxelViewExtractor::VoxelViewExtractor(const VoschFeatureParams& features, std::string method)
    : features_(features), method_(std::move(method)) {
  PB_CHECK(features_.Validate().ok()) << features_.Validate().message();
}

std::string VoxelViewExtractor::ParamsKey() const { return params::ToJson(features_).dump(); }

Result<std::shared_ptr<const VoxelizedView>> VoxelViewExtractor::Extract(const Sample& sample,
                                                                         StageTimes* times) const {
  return Share(VoxelizeView(sample, features_, method_, times));
}

TrainingRowsExtractor::TrainingRowsExtractor(std::shared_ptr<const Extractor<VoxelizedView>> views,
                                             DescriptorKind kind, const ColorThresholds& thresholds,
                                             const BlockSpec* blocks)
    : views_(std::move(views)), kind_(kind), thresholds_(thresholds), subdivide_(blocks != nullptr) {
  PB_CHECK(views_ != nullptr);
  if (blocks) blocks_ = *blocks;
}

std::string TrainingRowsExtractor::ParamsKey() const {
  nlohmann::json j;
  j["views"] = views_->Name();
  j["view_params"] = views_->ParamsKey();
  j["descriptor"] = DescriptorName(kind_);
  j["thresholds"] = thresholds_.rgb;
  if (subdivide_) {
    j["blocks"] = {blocks_.block_voxels, blocks_.block_stride_voxels, blocks_.min_block_voxels};
  }
  return j.dump();
}

std::vector<std::vector<float>> TrainingRowsExtractor::RowsOf(const VoxelizedView& view) const {
  std::vector<std::vector<float>> rows;
  if (subdivide_) {
    rows = SubdivisionDescriptors(view, kind_, thresholds_, blocks_.block_voxels, blocks_.block_stride_voxels,
                                  blocks_.min_block_voxels);
  }
  if (rows.empty()) rows.push_back(ComputeDescriptor(view, kind_, thresholds_));
  return rows;
}

Result<DescriptorPtr> TrainingRowsExtractor::Extract(const Sample& sample, StageTimes*) const {
  PB_ASSIGN_OR_RETURN(std::shared_ptr<const VoxelizedView> view, views_->Extract(sample, nullptr));
  return Share(Result<Descriptor>(Descriptor::FromRows(RowsOf(*view))));
}

}  // namespace perceptbench::p15
