#include "methods/baselines/vfh_nn/vfh_nn_pose.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status VfhNnPoseParams::Validate() const {
  PB_RETURN_IF_ERROR(params::Nested("vfh", vfh.Validate()));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_hypotheses", max_hypotheses, 1, 1000));
  return Status::Ok();
}

namespace {

/// Mean of the finite points, metres, in the cloud's frame. REQUIRES a non-null cloud with at least
/// one finite point (ComputeVfh succeeded on it).
Eigen::Vector3d FiniteCentroid(const pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  size_t n = 0;
  for (const auto& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    sum += Eigen::Vector3d(p.x, p.y, p.z);
    ++n;
  }
  PB_CHECK(n > 0);
  return sum / double(n);
}

}  // namespace

Result<std::unique_ptr<PoseEstimator>> VfhNnPoseEstimator::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<PoseEstimator, VfhNnPoseEstimator, VfhNnPoseParams>(params_json);
}

VfhNnPoseEstimator::VfhNnPoseEstimator(const VfhNnPoseParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json VfhNnPoseEstimator::ParamsJson() const { return params::ToJson(params_); }

Status VfhNnPoseEstimator::Train(const PoseTrainingSet& training) {
  const std::string name = kName;
  if (training.views.empty()) return InvalidInput(name + ": no training views (this method learns from views)");
  std::set<std::string> model_ids;
  for (const CadModel& m : training.models) {
    if (m.id.empty()) return InvalidInput(name + ": a model has an empty id");
    if (!model_ids.insert(m.id).second) return InvalidInput(name + ": model id \"" + m.id + "\" appears twice");
  }
  std::vector<Entry> database;
  database.reserve(training.views.size());
  for (size_t i = 0; i < training.views.size(); ++i) {
    const TrainingView& v = training.views[i];
    const std::string context = name + ": training view " + std::to_string(i) + " of " +
                                std::to_string(training.views.size()) + " (\"" + v.view.id + "\", model \"" +
                                v.model_id + "\")";
    if (model_ids.count(v.model_id) == 0) return InvalidInput(context + ": model not in the training set's models");
    if (!v.T_cam_obj.matrix().allFinite()) return InvalidInput(context + ": non-finite T_cam_obj");
    Result<std::vector<float>> descriptor = ComputeVfh(v.view, params_.vfh, nullptr);
    if (!descriptor.ok()) return Status(descriptor.status().code(), context + ": " + descriptor.status().message());
    Entry e;
    e.view_id = v.view.id;
    e.model_id = v.model_id;
    e.descriptor = std::move(descriptor).value();
    e.R_cam_obj = v.T_cam_obj.rotation();
    e.centroid_obj = v.T_cam_obj.inverse() * FiniteCentroid(*v.view.cloud);
    database.push_back(std::move(e));
  }
  database_ = std::move(database);
  return Status::Ok();
}

RecognitionResult VfhNnPoseEstimator::Recognize(const Sample& sample) const {
  RecognitionResult result;
  if (database_.empty()) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Recognize)");
    return result;
  }
  Result<std::vector<float>> descriptor = ComputeVfh(sample, params_.vfh, &result.times);
  if (!descriptor.ok()) {
    result.status = descriptor.status();
    return result;
  }
  std::vector<double> distance(database_.size());
  std::vector<size_t> order(database_.size());
  {
    ScopedStageTimer timer(&result.times, "search");
    for (size_t i = 0; i < database_.size(); ++i) {
      distance[i] = HistogramDistance(params_.vfh.metric, descriptor.value(), database_[i].descriptor);
    }
    std::iota(order.begin(), order.end(), size_t{0});
    const size_t keep = std::min(order.size(), static_cast<size_t>(params_.max_hypotheses));
    std::partial_sort(order.begin(), order.begin() + keep, order.end(), [&](size_t a, size_t b) {
      return distance[a] != distance[b] ? distance[a] < distance[b] : a < b;
    });
    order.resize(keep);
  }
  ScopedStageTimer timer(&result.times, "pose");
  const Eigen::Vector3d centroid_cam = FiniteCentroid(*sample.cloud);
  for (size_t i : order) {
    const Entry& e = database_[i];
    Hypothesis h;
    h.model_id = e.model_id;
    h.T_cam_obj.linear() = e.R_cam_obj;
    h.T_cam_obj.translation() = centroid_cam - e.R_cam_obj * e.centroid_obj;
    h.score = -distance[i];
    h.attributes["nearest_view"] = e.view_id;
    h.attributes["distance"] = params::FormatNumber(distance[i]);
    result.hypotheses.push_back(std::move(h));
  }
  return result;
}

}  // namespace perceptbench
