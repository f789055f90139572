#include "methods/p03_lidar_templates/global_pca.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "methods/api/input_check.h"
#include "methods/api/label_ranking.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status GlobalPcaParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("min_points", min_points, 3, 1e7));
  return Status::Ok();
}

std::array<double, 3> GlobalPcaFeature(const p03::Cloud& cloud) {
  PB_CHECK(!cloud.empty()) << "GlobalPcaFeature: empty cloud";
  const double n = static_cast<double>(cloud.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : cloud) mean += Eigen::Vector3d(p.x, p.y, p.z);
  mean /= n;
  Eigen::Matrix2d cov_xy = Eigen::Matrix2d::Zero();
  double var_z = 0.0;
  for (const auto& p : cloud) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - mean;
    cov_xy += d.head<2>() * d.head<2>().transpose();
    var_z += d.z() * d.z();
  }
  cov_xy /= n;
  var_z /= n;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov_xy, Eigen::EigenvaluesOnly);
  const Eigen::Vector2d ev = solver.eigenvalues();  // ascending
  return {std::max(0.0, ev(0)), std::max(0.0, ev(1)), var_z};
}

Result<std::unique_ptr<ObjectClassifier>> GlobalPcaClassifier::Create(const nlohmann::json& params_json) {
  PB_ASSIGN_OR_RETURN(const GlobalPcaParams p, params::FromJson<GlobalPcaParams>(params_json));
  return std::unique_ptr<ObjectClassifier>(std::make_unique<GlobalPcaClassifier>(p));
}

GlobalPcaClassifier::GlobalPcaClassifier(const GlobalPcaParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json GlobalPcaClassifier::ParamsJson() const { return params::ToJson(params_); }

Status GlobalPcaClassifier::Train(const std::vector<LabeledSample>& training) {
  PB_RETURN_IF_ERROR(CheckTrainingSet(kName, training));
  std::vector<Entry> database;
  for (size_t i = 0; i < training.size(); ++i) {
    const LabeledSample& s = training[i];
    const std::string context = TrainingSampleContext(kName, training, i);
    Result<p03::Segment> segment = p03::PrepareSegment(s.sample, kName, static_cast<size_t>(params_.min_points));
    if (!segment.ok()) return Status(segment.status().code(), context + ": " + segment.status().message());
    database.push_back(Entry{s.sample.id, s.label, GlobalPcaFeature(*segment.value().points)});
  }
  database_ = std::move(database);
  return Status::Ok();
}

ClassificationResult GlobalPcaClassifier::Classify(const Sample& sample) const {
  ClassificationResult result;
  if (database_.empty()) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Classify)");
    return result;
  }
  ScopedStageTimer descriptor_timer(&result.times, "descriptor");
  Result<p03::Segment> segment = p03::PrepareSegment(sample, kName, static_cast<size_t>(params_.min_points));
  if (!segment.ok()) {
    result.status = segment.status();
    return result;
  }
  const std::array<double, 3> f = GlobalPcaFeature(*segment.value().points);
  descriptor_timer.Stop();
  ScopedStageTimer search_timer(&result.times, "search");
  NearestPerLabel best;
  for (const Entry& e : database_) {
    const double d = std::sqrt((f[0] - e.feature[0]) * (f[0] - e.feature[0]) +
                               (f[1] - e.feature[1]) * (f[1] - e.feature[1]) +
                               (f[2] - e.feature[2]) * (f[2] - e.feature[2]));
    best.Offer(e.label, d, e.id);
  }
  result.ranking = best.Ranking();
  return result;
}

}  // namespace perceptbench
