#include "methods/baselines/opencv_rgbd_odometry/opencv_rgbd_odometry.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd.hpp>

#include <algorithm>
#include <cmath>
#include <vector>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct CvFrame {
  cv::Mat grey, depth, mask;
};

CvFrame ToCv(const SequenceFrame& frame, const OpencvRgbdOdometryParams& p) {
  CvFrame out;
  const cv::Mat rgb(frame.rgb.height, frame.rgb.width, CV_8UC3, const_cast<uint8_t*>(frame.rgb.data.data()));
  cv::cvtColor(rgb, out.grey, cv::COLOR_RGB2GRAY);
  cv::Mat(frame.depth.height, frame.depth.width, CV_32FC1, const_cast<float*>(frame.depth.data.data()))
      .copyTo(out.depth);
  out.mask = (out.depth >= float(p.min_depth_m)) & (out.depth <= float(p.max_depth_m));
  return out;
}

// The rgbd module's odometry for these intrinsics: OpenCV's pyramid (iterations 7, 7, 7, 10 finest
// to coarsest), with fewer levels where the coarsest would be under min_level_px on its short side.
cv::Ptr<cv::rgbd::Odometry> MakeOdometry(const CameraIntrinsics& k, const OpencvRgbdOdometryParams& p) {
  const cv::Mat K = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  int levels = 4;
  while (levels > 1 && (std::min(k.width, k.height) >> (levels - 1)) < p.min_level_px) --levels;
  std::vector<int> iterations(levels, 7);
  iterations.back() = 10;
  const std::vector<float> gradients(levels, float(p.min_gradient_magnitude));
  const float min_d = float(p.min_depth_m), max_d = float(p.max_depth_m);
  const float diff = float(p.max_depth_diff_m), part = float(p.max_points_part);
  if (p.algorithm == RgbdOdometryAlgorithm::kRgbd) {
    auto o = cv::rgbd::RgbdOdometry::create(K, min_d, max_d, diff, iterations, gradients, part);
    o->setMaxTranslation(p.max_translation_m);
    o->setMaxRotation(p.max_rotation_deg);
    return o;
  }
  auto o = cv::rgbd::RgbdICPOdometry::create(K, min_d, max_d, diff, part, iterations, gradients);
  o->setMaxTranslation(p.max_translation_m);
  o->setMaxRotation(p.max_rotation_deg);
  return o;
}

}  // namespace

Status OpencvRgbdOdometryParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireGreater("min_depth_m", min_depth_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("max_depth_m", max_depth_m, min_depth_m));
  PB_RETURN_IF_ERROR(params::RequireGreater("max_depth_diff_m", max_depth_diff_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_points_part", max_points_part, 1e-4, 1.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_gradient_magnitude", min_gradient_magnitude, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("max_translation_m", max_translation_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_rotation_deg", max_rotation_deg, 1e-3, 180.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_level_px", min_level_px, 1, 10000));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_valid_pixels", min_valid_pixels, 1, 100000000));
  return Status::Ok();
}

struct OpencvRgbdOdometry::State {
  cv::Ptr<cv::rgbd::Odometry> odometry;
  CameraIntrinsics intrinsics;
  bool has_previous = false;
  CvFrame previous;
  Pose T_world_camera = Pose::Identity();
  OdometryResult result;
};

Result<std::unique_ptr<OdometryEstimator>> OpencvRgbdOdometry::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<OdometryEstimator, OpencvRgbdOdometry, OpencvRgbdOdometryParams>(params_json);
}

OpencvRgbdOdometry::OpencvRgbdOdometry(const OpencvRgbdOdometryParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}
OpencvRgbdOdometry::~OpencvRgbdOdometry() = default;

nlohmann::json OpencvRgbdOdometry::ParamsJson() const { return params::ToJson(params_); }

Status OpencvRgbdOdometry::Begin(const OdometrySetup& setup) {
  state_ = std::make_unique<State>();
  state_->T_world_camera = setup.T_world_first_camera;
  return Status::Ok();
}

OdometryStepResult OpencvRgbdOdometry::Step(const SequenceFrame& frame) {
  OdometryStepResult step;
  step.index = frame.index;
  step.timestamp_s = frame.timestamp_s;
  const std::string context = std::string(kName) + ": frame " + std::to_string(frame.index) + ": ";
  if (state_ == nullptr) {
    step.status = InvalidInput(context + "Step before Begin");
    return step;
  }
  State& s = *state_;
  step.T_world_camera = s.T_world_camera;
  const CameraIntrinsics& k = frame.intrinsics;
  if (frame.depth.empty() || frame.rgb.empty() || frame.depth.width != k.width || frame.depth.height != k.height ||
      frame.rgb.width != k.width || frame.rgb.height != k.height || frame.rgb.channels != 3) {
    step.status = InvalidInput(context + "needs depth and RGB of the intrinsics' size");
    return step;
  }
  ScopedStageTimer timer(&step.times, "rgbd_odometry");
  if (s.odometry.empty() || s.intrinsics.width != k.width || s.intrinsics.fx != k.fx) {
    s.odometry = MakeOdometry(k, params_);
    s.intrinsics = k;
  }
  CvFrame current = ToCv(frame, params_);
  if (cv::countNonZero(current.mask) < params_.min_valid_pixels) {
    step.status = InvalidInput(context + "fewer than " + std::to_string(params_.min_valid_pixels) +
                               " pixels with depth in range");
    return step;
  }
  if (s.has_previous) {
    cv::Mat Rt;
    bool ok = false;
    try {
      ok = s.odometry->compute(s.previous.grey, s.previous.depth, s.previous.mask, current.grey, current.depth,
                               current.mask, Rt);
    } catch (const cv::Exception& e) {
      step.status = InvalidInput(context + "cv::rgbd::RgbdOdometry: " + e.what());
    }
    if (ok && Rt.rows == 4 && Rt.cols == 4) {
      Pose T_cur_prev = Pose::Identity();
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) T_cur_prev.matrix()(r, c) = Rt.at<double>(r, c);
      }
      s.T_world_camera = s.T_world_camera * T_cur_prev.inverse();
    } else if (step.status.ok()) {
      step.status = InvalidInput(context + "cv::rgbd::RgbdOdometry found no motion (too few matches or over the limits)");
    }
  }
  s.previous = std::move(current);
  s.has_previous = true;
  step.T_world_camera = s.T_world_camera;
  if (step.status.ok()) s.result.trajectory.push_back(StampedPose::FromPose(frame.timestamp_s, s.T_world_camera));
  s.result.times.Merge(step.times);
  return step;
}

OdometryResult OpencvRgbdOdometry::End() {
  OdometryResult result;
  if (state_ == nullptr) {
    result.status = InvalidInput(std::string(kName) + ": End before Begin");
    return result;
  }
  result = std::move(state_->result);
  if (result.trajectory.empty()) result.status = InvalidInput(std::string(kName) + ": no frame succeeded");
  return result;
}

}  // namespace perceptbench
