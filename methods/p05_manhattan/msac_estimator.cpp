#include "methods/p05_manhattan/msac_estimator.h"

#include <nlohmann/json.hpp>

#include <string>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"

namespace perceptbench::p05 {

Status ManhattanMsacParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("budget", budget, 1, 1 << 20));
  PB_RETURN_IF_ERROR(params::RequireInRange("threshold_deg", threshold_deg, 1e-3, 30.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("outlier_multiplier", outlier_multiplier, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("label_threshold_deg", label_threshold_deg, 1e-3, 45.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_n2_norm_m", min_n2_norm_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_valid_pixels", min_valid_pixels, 3));
  return Status::Ok();
}

Result<std::unique_ptr<ManhattanEstimator>> ManhattanMsacEstimator::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<ManhattanEstimator, ManhattanMsacEstimator, ManhattanMsacParams>(params_json);
}

ManhattanMsacEstimator::ManhattanMsacEstimator(const ManhattanMsacParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json ManhattanMsacEstimator::ParamsJson() const { return params::ToJson(params_); }

ManhattanResult ManhattanMsacEstimator::Estimate(const OrientedGrid& grid, const ManhattanPrior& prior) const {
  ManhattanResult result;
  const std::string context = std::string(kName) + ": ";
  if (grid.width <= 0 || grid.height <= 0) {
    result.status = InvalidInput(context + "empty grid");
    return result;
  }
  if (grid.points.size() != grid.size() || grid.normals.size() != grid.size()) {
    result.status = InvalidInput(context + "grid is " + std::to_string(grid.width) + "x" + std::to_string(grid.height) +
                                 " but has " + std::to_string(grid.points.size()) + " points and " +
                                 std::to_string(grid.normals.size()) + " normals");
    return result;
  }
  if (!prior.up_camera.allFinite() || !(prior.up_camera.norm() > 0.0)) {
    result.status = InvalidInput(context + "prior.up_camera is zero or not finite");
    return result;
  }
  ScopedStageTimer collect_timer(&result.times, "collect");
  const ScoringSet set = CollectValidPixels(grid);
  collect_timer.Stop();
  result.diagnostics.emplace_back("valid_pixels", double(set.size()));
  if (set.size() < size_t(params_.min_valid_pixels)) {
    result.status = InvalidInput(context + "too few valid normals: " + std::to_string(set.size()) + " < min_valid_pixels " +
                                 std::to_string(params_.min_valid_pixels));
    return result;
  }
  ScopedStageTimer hypotheses_timer(&result.times, "hypotheses");
  const std::vector<std::vector<BudgetBest>> best =
      BestAtBudgets(set, {params_.budget}, {params_.scorer}, params_.Scoring(), params_.min_n2_norm_m, prior.seed);
  hypotheses_timer.Stop();
  const BudgetBest& winner = best.front().front();
  if (!winner.found) {
    result.status = InvalidInput(context + "every one of " + std::to_string(params_.budget) +
                                 " draws was degenerate (|N2| < min_n2_norm_m)");
    return result;
  }
  result.R_cam_world = StableAxes(winner.axes, prior);
  ScopedStageTimer labels_timer(&result.times, "labels");
  result.labels = LabelPixels(grid, result.R_cam_world, params_.label_threshold_deg);
  labels_timer.Stop();
  result.diagnostics.emplace_back("inliers", double(winner.score.inliers));
  result.diagnostics.emplace_back("cost", winner.cost);
  return result;
}

}  // namespace perceptbench::p05
