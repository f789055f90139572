// opencv_rgbd_odometry: frame-to-frame dense RGB-D odometry by OpenCV contrib's rgbd module:
// cv::rgbd::RgbdOdometry (Steinbruecker, Sturm, Cremers, "Real-time visual odometry from dense RGB-D
// images", ICCV Workshops 2011: photometric error over an image pyramid, depth for the warp) or
// cv::rgbd::RgbdICPOdometry (the same plus point-to-plane ICP on the depth; the default). p10's
// labelled substitute for FOVIS (not in Debian) computed on the rendered frames themselves.
//
// Per frame: grey of the RGB, depth in metres, mask = depth in [min_depth_m, max_depth_m]; compute()
// from the previous frame (source) to this one (destination) gives Rt with dst_p = Rt src_p, i.e.
// T_cur_prev; T_world_cur = T_world_prev * Rt^-1. A frame where compute() fails (too few valid
// pixels, no solution, a motion over OpenCV's translation / rotation limits) keeps the previous pose,
// is a failed step (the odometer's outage) and becomes the next source frame.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <memory>
#include <string>
#include <utility>

#include "datasets/core/status.h"
#include "methods/api/odometry_estimator.h"

namespace perceptbench {

/// Which of the rgbd module's frame-to-frame odometries: photometric (RgbdOdometry, Steinbruecker
/// 2011) or photometric plus point-to-plane ICP (RgbdICPOdometry).
enum class RgbdOdometryAlgorithm { kRgbd, kRgbdIcp };
inline std::array<std::pair<RgbdOdometryAlgorithm, const char*>, 2> EnumNames(RgbdOdometryAlgorithm) {
  return {{{RgbdOdometryAlgorithm::kRgbd, "rgbd"}, {RgbdOdometryAlgorithm::kRgbdIcp, "rgbd_icp"}}};
}

struct OpencvRgbdOdometryParams {
  // rgbd_icp: the photometric RgbdOdometry alone loses 3 of the 8 frames of the conformance drive
  // (smooth colours at 64 x 48, tests/methods/conformance); with ICP every frame is tracked.
  RgbdOdometryAlgorithm algorithm = RgbdOdometryAlgorithm::kRgbdIcp;
  // OpenCV's defaults (cv::rgbd::Odometry::DEFAULT_*) unless noted.
  double min_depth_m = 0.4;      // Kinect v1: no depth below ~0.5 m (0.4 m kept for other sensors)
  double max_depth_m = 4.0;      // OpenCV's 4 m, the Kinect v1 range the noise model trusts
  double max_depth_diff_m = 0.07;
  double max_points_part = 0.07;  // share of the pixels used per pyramid level
  double min_gradient_magnitude = 10.0;  // grey-level gradient a pixel needs (every level)
  double max_translation_m = 0.15;  // per frame: 1.5 m/s at 10 Hz (a walk is ~0.9)
  double max_rotation_deg = 15.0;
  // Not OpenCV's: its 4-level pyramid loses the top levels on small images until the coarsest keeps
  // this many pixels on its short side (a 640 x 480 frame keeps all 4: 60 px; 64 x 48 keeps 2).
  int min_level_px = 20;
  // A frame with fewer pixels of depth in range fails (a choice: 100, a 10 x 10 patch).
  int min_valid_pixels = 100;
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("algorithm", algorithm);
    f("min_depth_m", min_depth_m);
    f("max_depth_m", max_depth_m);
    f("max_depth_diff_m", max_depth_diff_m);
    f("max_points_part", max_points_part);
    f("min_gradient_magnitude", min_gradient_magnitude);
    f("max_translation_m", max_translation_m);
    f("max_rotation_deg", max_rotation_deg);
    f("min_level_px", min_level_px);
    f("min_valid_pixels", min_valid_pixels);
  }
};

class OpencvRgbdOdometry final : public OdometryEstimator {
 public:
  static constexpr const char* kName = "opencv_rgbd_odometry";
  static Result<std::unique_ptr<OdometryEstimator>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit OpencvRgbdOdometry(const OpencvRgbdOdometryParams& params);
  ~OpencvRgbdOdometry() override;

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  Status Begin(const OdometrySetup& setup) override;
  /// Stage "rgbd_odometry". Needs depth and RGB of the intrinsics' size.
  OdometryStepResult Step(const SequenceFrame& frame) override;
  OdometryResult End() override;

 private:
  struct State;
  OpencvRgbdOdometryParams params_;
  std::unique_ptr<State> state_;  // null before Begin
};

}  // namespace perceptbench
