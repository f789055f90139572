#include "methods/p03_lidar_templates/template_icp.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "methods/api/input_check.h"
#include "methods/api/label_ranking.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status TemplateIcpParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_leaf_m", voxel_leaf_m, 0.0, 100.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_points", max_points, 0, 1e7));
  if (max_points > 0 && max_points < 6) return params::FieldError("max_points", "must be 0 (no cap) or >= 6");
  PB_RETURN_IF_ERROR(params::RequireInRange("max_iterations", max_iterations, 1, 10000));
  PB_RETURN_IF_ERROR(params::RequireGreater("translation_epsilon_m", translation_epsilon_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("rotation_epsilon_rad", rotation_epsilon_rad, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("mse_relative_epsilon", mse_relative_epsilon, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("max_correspondence_m", max_correspondence_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("yaw_starts", yaw_starts, 1, 360));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_points", min_points, 6, 1e7));
  return Status::Ok();
}

Result<std::unique_ptr<ObjectClassifier>> TemplateIcpClassifier::Create(const nlohmann::json& params_json) {
  PB_ASSIGN_OR_RETURN(const TemplateIcpParams p, params::FromJson<TemplateIcpParams>(params_json));
  return std::unique_ptr<ObjectClassifier>(std::make_unique<TemplateIcpClassifier>(p));
}

TemplateIcpClassifier::TemplateIcpClassifier(const TemplateIcpParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json TemplateIcpClassifier::ParamsJson() const { return params::ToJson(params_); }

p03::IcpSettings TemplateIcpClassifier::Settings() const {
  p03::IcpSettings s;
  s.criteria.max_iterations = params_.max_iterations;
  s.criteria.translation_epsilon_m = params_.translation_epsilon_m;
  s.criteria.rotation_epsilon_rad = params_.rotation_epsilon_rad;
  s.criteria.mse_relative_epsilon = params_.mse_relative_epsilon;
  s.criteria.max_correspondence_m = params_.max_correspondence_m;
  s.initial_yaws_rad.clear();
  for (int k = 0; k < params_.yaw_starts; ++k) s.initial_yaws_rad.push_back(2.0 * M_PI * k / params_.yaw_starts);
  return s;
}

Result<TemplateIcpClassifier::Prepared> TemplateIcpClassifier::Prepare(const Sample& sample) const {
  PB_ASSIGN_OR_RETURN(const p03::Segment segment,
                      p03::PrepareSegment(sample, kName, static_cast<size_t>(params_.min_points)));
  const p03::Cloud::Ptr down = p03::VoxelDownsample(*segment.points, params_.voxel_leaf_m, params_.max_points);
  if (down->size() < 6) {
    return InvalidInput(std::string(kName) + ": sample \"" + sample.id + "\": empty_input: " +
                        std::to_string(down->size()) + " points after downsampling (need >= 6)");
  }
  Prepared prepared;
  // Sec. IV-A: the offset comes from the full segment (its centre of mass / ground), not the voxels.
  prepared.offset = p03::PrealignOffset(*segment.points, segment.ground_z_m, params_.alignment);
  prepared.cloud = p03::Translated(*down, prepared.offset);
  return prepared;
}

Status TemplateIcpClassifier::Train(const std::vector<LabeledSample>& training) {
  PB_RETURN_IF_ERROR(CheckTrainingSet(kName, training));
  std::vector<Template> templates;
  templates.reserve(training.size());
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    const std::string context = TrainingSampleContext(kName, training, i);
    Result<Prepared> prepared = Prepare(s.sample);
    if (!prepared.ok()) return Status(prepared.status().code(), context + ": " + prepared.status().message());
    const p03::Cloud::Ptr cloud = prepared.value().cloud;
    templates.push_back(Template{s.sample.id, s.label, cloud, p03::PointIndex(cloud)});
  }
  templates_ = std::move(templates);
  return Status::Ok();
}

ClassificationResult TemplateIcpClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  if (templates_.empty()) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Classify)");
    return result;
  }
  ScopedStageTimer prealign_timer(&result.times, "prealign");
  Result<Prepared> prepared = Prepare(sample);
  if (!prepared.ok()) {
    result.status = prepared.status();
    return result;
  }
  const p03::Cloud& test = *prepared.value().cloud;
  const p03::PointIndex test_index(prepared.value().cloud);
  const p03::IcpSettings settings = Settings();
  prealign_timer.Stop();

  NearestPerLabel best;
  for (const Template& t : templates_) {
    p03::AlignmentOutcome aligned;
    {
      ScopedStageTimer timer(params_.alignment == p03::Alignment::kNone ? nullptr : &result.times, "icp");
      aligned = p03::AlignToTemplate(test, t.index, params_.alignment, settings);
    }
    double residual = 0.0;
    {
      ScopedStageTimer timer(&result.times, "score");
      residual = params_.residual == p03::Residual::kEq1
                     ? p03::IcpResidualEq1(test, aligned.T_template_test, t.index, params_.squared_norm)
                     : p03::SymmetricResidualEq2(test, test_index, aligned.T_template_test, t.index,
                                                 params_.squared_norm);
    }
    if (!std::isfinite(residual)) continue;
    best.Offer(t.label, residual, t.id);
  }
  ScopedStageTimer search_timer(&result.times, "search");
  if (best.empty()) {
    result.status = InternalError(std::string(kName) + ": sample \"" + sample.id + "\": no finite residual");
    return result;
  }
  result.ranking = best.Ranking();
  return result;
}

}  // namespace perceptbench
