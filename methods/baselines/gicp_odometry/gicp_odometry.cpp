#include "methods/baselines/gicp_odometry/gicp_odometry.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status GicpOdometryParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireAtLeast("pixel_stride", pixel_stride, 1));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_depth_m", min_depth_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("max_depth_m", max_depth_m, min_depth_m));
  PB_RETURN_IF_ERROR(params::RequireInRange("voxel_leaf_m", voxel_leaf_m, 0.001, 1.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 4));  // PCL's min correspondences
  PB_RETURN_IF_ERROR(params::RequireGreater("max_correspondence_m", max_correspondence_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("max_iterations", max_iterations, 1));
  PB_RETURN_IF_ERROR(params::RequireGreater("transformation_epsilon", transformation_epsilon, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("rotation_epsilon", rotation_epsilon, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("correspondence_randomness", correspondence_randomness, 3));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("max_optimizer_iterations", max_optimizer_iterations, 1));
  PB_RETURN_IF_ERROR(params::RequireInRange("map_voxel_m", map_voxel_m, 0.001, 10.0));
  return Status::Ok();
}

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// One map voxel's running sums (world metres, RGB 0..255).
struct MapVoxel {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d rgb_sum = Eigen::Vector3d::Zero();
  int count = 0;
  int color_count = 0;  // points that came with a colour
};

// 21 bits per axis: +-2^20 voxels (52 km at 5 cm) around the world origin.
int64_t VoxelKey(const Eigen::Vector3f& p, double voxel_m) {
  int64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const int64_t i = static_cast<int64_t>(std::floor(p[a] / voxel_m)) + (int64_t{1} << 20);
    key = (key << 21) | (std::clamp<int64_t>(i, 0, (int64_t{1} << 21) - 1));
  }
  return key;
}

}  // namespace

struct GicpOdometry::State {
  OdometrySetup setup;
  Cloud::Ptr target;  // the last registered frame's downsampled cloud, camera frame
  Pose T_world_prev = Pose::Identity();
  Pose last_motion = Pose::Identity();  // T_prev_cur of the last registration
  Trajectory trajectory;
  std::unordered_map<int64_t, MapVoxel> map;
  StageTimes times;
};

Result<std::unique_ptr<OdometryEstimator>> GicpOdometry::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<OdometryEstimator, GicpOdometry, GicpOdometryParams>(params_json);
}

GicpOdometry::GicpOdometry(const GicpOdometryParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
GicpOdometry::~GicpOdometry() = default;

nlohmann::json GicpOdometry::ParamsJson() const { return params::ToJson(params_); }

Status GicpOdometry::Begin(const OdometrySetup& setup) {
  if (!setup.T_world_first_camera.matrix().allFinite()) {
    return InvalidInput(std::string(kName) + ": T_world_first_camera is not finite");
  }
  state_ = std::make_unique<State>();
  state_->setup = setup;
  state_->T_world_prev = setup.T_world_first_camera;
  return Status::Ok();
}

namespace {

// The frame's valid depth pixels as camera-frame points, plus the colours of the same pixels (empty
// when the frame has no matching rgb).
Result<Cloud::Ptr> DepthCloud(const SequenceFrame& frame, const GicpOdometryParams& p,
                              std::vector<std::array<uint8_t, 3>>* colors) {
  const DepthImage& depth = frame.depth;
  if (depth.empty() || depth.channels != 1) return InvalidInput("frame has no depth image");
  if (depth.width != frame.intrinsics.width || depth.height != frame.intrinsics.height) {
    return InvalidInput("depth is " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                        " but the intrinsics are " + std::to_string(frame.intrinsics.width) + "x" +
                        std::to_string(frame.intrinsics.height));
  }
  const bool with_rgb = frame.rgb.width == depth.width && frame.rgb.height == depth.height && frame.rgb.channels == 3;
  auto cloud = pcl::make_shared<Cloud>();
  for (int v = 0; v < depth.height; v += p.pixel_stride) {
    for (int u = 0; u < depth.width; u += p.pixel_stride) {
      const float z = depth.at(u, v);
      if (!std::isfinite(z) || z < p.min_depth_m || z > p.max_depth_m) continue;
      const Eigen::Vector3d q = frame.intrinsics.Unproject(u, v, z);
      cloud->push_back(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())));
      if (with_rgb) colors->push_back({frame.rgb.at(u, v, 0), frame.rgb.at(u, v, 1), frame.rgb.at(u, v, 2)});
    }
  }
  cloud->is_dense = true;
  return cloud;
}

// T_target_source by GICP from `guess`; `fitness_m2` gets PCL's fitness score.
Result<Pose> Register(const Cloud::Ptr& source, const Cloud::Ptr& target, const Pose& guess, const GicpOdometryParams& p,
                      double* fitness_m2) {
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
  gicp.setMaxCorrespondenceDistance(p.max_correspondence_m);
  gicp.setMaximumIterations(p.max_iterations);
  gicp.setTransformationEpsilon(p.transformation_epsilon);
  gicp.setRotationEpsilon(p.rotation_epsilon);
  gicp.setCorrespondenceRandomness(p.correspondence_randomness);
  gicp.setMaximumOptimizerIterations(p.max_optimizer_iterations);
  gicp.setInputSource(source);
  gicp.setInputTarget(target);
  Cloud aligned;
  try {
    gicp.align(aligned, guess.matrix().cast<float>());
  } catch (const std::exception& e) {
    return InternalError(std::string("GICP threw: ") + e.what());
  }
  const Eigen::Matrix4d motion = gicp.getFinalTransformation().cast<double>();
  if (!gicp.hasConverged() || !motion.allFinite()) return InternalError("GICP did not converge");
  *fitness_m2 = gicp.getFitnessScore(p.max_correspondence_m);
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(motion.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  T.translation() = motion.topRightCorner<3, 1>();
  return T;
}

}  // namespace

OdometryStepResult GicpOdometry::Step(const SequenceFrame& frame) {
  OdometryStepResult step;
  step.index = frame.index;
  step.timestamp_s = frame.timestamp_s;
  const std::string context = std::string(kName) + ": frame " + std::to_string(frame.index);
  if (state_ == nullptr) {
    step.status = InvalidInput(context + ": Step before Begin");
    return step;
  }
  State& s = *state_;
  const Pose guess = params_.initial_guess == OdometryGuess::kConstantVelocity ? s.last_motion : Pose::Identity();
  step.T_world_camera = s.target ? s.T_world_prev * guess : s.T_world_prev;

  std::vector<std::array<uint8_t, 3>> colors;
  ScopedStageTimer cloud_timer(&step.times, "cloud");
  Result<Cloud::Ptr> raw = DepthCloud(frame, params_, &colors);
  cloud_timer.Stop();
  if (!raw.ok()) {
    step.status = raw.status().WithContext(context);
    return step;
  }
  auto cloud = pcl::make_shared<Cloud>();
  if (raw.value()->size() >= size_t(params_.min_points)) {
    ScopedStageTimer timer(&step.times, "downsample");
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setLeafSize(float(params_.voxel_leaf_m), float(params_.voxel_leaf_m), float(params_.voxel_leaf_m));
    grid.setInputCloud(raw.value());
    grid.filter(*cloud);
  }
  step.diagnostics.push_back({"points", double(cloud->size())});
  if (cloud->size() < size_t(params_.min_points)) {
    step.status = InvalidInput(context + ": " + std::to_string(cloud->size()) + " points after downsampling, fewer than " +
                               std::to_string(params_.min_points) + " (empty_input)");
    return step;
  }

  Pose T_world_cur = s.T_world_prev;
  if (s.target) {
    ScopedStageTimer timer(&step.times, "registration");
    double fitness_m2 = 0.0;
    Result<Pose> motion = Register(cloud, s.target, guess, params_, &fitness_m2);
    if (!motion.ok()) {
      step.status = motion.status().WithContext(context);
      return step;
    }
    step.diagnostics.push_back({"fitness_m2", fitness_m2});
    s.last_motion = motion.value();
    T_world_cur = s.T_world_prev * motion.value();
  }
  step.T_world_camera = T_world_cur;
  s.T_world_prev = T_world_cur;
  s.target = cloud;
  s.trajectory.push_back(StampedPose::FromPose(frame.timestamp_s, T_world_cur));

  if (params_.build_map) {
    ScopedStageTimer timer(&step.times, "map");
    const Eigen::Isometry3f T = T_world_cur.cast<float>();
    const Cloud& points = *raw.value();
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3f p = T * points[i].getVector3fMap();
      MapVoxel& voxel = s.map[VoxelKey(p, params_.map_voxel_m)];
      voxel.sum += p.cast<double>();
      if (!colors.empty()) {
        voxel.rgb_sum += Eigen::Vector3d(colors[i][0], colors[i][1], colors[i][2]);
        ++voxel.color_count;
      }
      ++voxel.count;
    }
  }
  s.times.Merge(step.times);
  return step;
}

OdometryResult GicpOdometry::End() {
  OdometryResult result;
  if (state_ == nullptr) {
    result.status = InvalidInput(std::string(kName) + ": End before Begin");
    return result;
  }
  State& s = *state_;
  result.trajectory = s.trajectory;
  if (s.trajectory.empty()) result.status = InvalidInput(std::string(kName) + ": no frame was registered");
  {
    ScopedStageTimer timer(&s.times, "map");
    std::vector<int64_t> keys;
    keys.reserve(s.map.size());
    for (const auto& [key, voxel] : s.map) keys.push_back(key);
    std::sort(keys.begin(), keys.end());  // a deterministic order, whatever the hash table's
    bool colored = !keys.empty();
    for (int64_t key : keys) colored = colored && s.map.at(key).color_count == s.map.at(key).count;
    for (int64_t key : keys) {
      const MapVoxel& voxel = s.map.at(key);
      result.map.points.push_back((voxel.sum / voxel.count).cast<float>());
      if (colored) {
        const Eigen::Vector3d c = (voxel.rgb_sum / voxel.count).array().round();
        result.map.colors.push_back({uint8_t(c.x()), uint8_t(c.y()), uint8_t(c.z())});
      }
    }
  }
  result.times = s.times;
  return result;
}

}  // namespace perceptbench
