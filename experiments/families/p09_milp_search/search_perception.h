// Rendered perception for the p09_milp_search family's mode "perception" (issue 23, experiment 5;
// beyond the paper, which assumes the object is identified whenever a viewpoint is visited). The
// search world becomes a one-room Worlds building with textured products on stands
// (datasets/search_worlds/search_building.h); from each viewpoint the OSMesa renderer draws
// views_per_viewpoint views with a jittered camera; in each view the target object is
//   1. a candidate: a blob of the back-projection (cv::calcBackProject) of its hue-saturation
//      histogram, learnt from its reference views, thresholded and closed;
//   2. identified: SIFT (cv::SIFT) of the candidate's crop matched to a reference view's with Lowe's
//      ratio test (0.8) and a cv::findHomography RANSAC fit with >= min_inliers inliers, most of them
//      on the target's pixels (the render's instance mask).
// p(success at v) = identified views / views_per_viewpoint. A planner's route is then executed with
// detection outcomes drawn from those probabilities (ExecuteRoute).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/search_worlds/search_building.h"
#include "datasets/search_worlds/search_world.h"

namespace perceptbench::experiments {
class WorkerContext;
}

namespace perceptbench::experiments::p09 {

/// The camera, the jitter and the detector. None of it is in the paper: each default says its criterion
/// (all set before any run).
struct PerceptionParams {
  int views_per_viewpoint = 20;  // issue 23
  int width = 640;               // Kinect v1 RGB at its native size
  int height = 480;
  double camera_height_m = 1.2;  // a mobile robot's head camera (the height fixed_order_search looks from)
  // Pose jitter, one normal draw per view and component: a localisation error of 0.1 m (half of ROS
  // amcl's update_min_d, 0.2 m) and a pointing error of a few degrees.
  double jitter_position_m = 0.1;
  double jitter_yaw_deg = 5.0;
  double jitter_pitch_deg = 3.0;
  // Reference views of each product: a yaw ring at the product's centre height, 45 degrees apart, so
  // every face is seen head-on and at 45 degrees; distance 0.6 m, the nearest viewpoint radius.
  int reference_views = 8;
  double reference_distance_m = 0.6;
  // Hue-saturation histogram: 30 x 32 bins over H [0, 180), S [0, 256) (OpenCV's calcHist tutorial);
  // pixels with S < 60 or V < 32 carry no reliable hue and are left out (OpenCV's camshift sample).
  int hue_bins = 30;
  int saturation_bins = 32;
  int min_saturation = 60;
  int min_value = 32;
  // Back-projection (histogram scaled to a peak of 255) thresholded at 1/8 of the peak, closed with a
  // 5 x 5 ellipse to join label artwork broken by unsaturated print; a blob is a candidate from
  // min_blob_px (a 15 x 15 px patch, a few SIFT keypoints' support), the largest max_candidates first.
  int backprojection_threshold = 32;
  int min_blob_px = 225;
  int max_candidates = 3;
  double crop_margin = 0.25;  // each side of the blob's box grows by this share of its size
  double ratio = 0.8;         // Lowe's ratio test (issue 23)
  int min_inliers = 10;       // RANSAC inliers (issue 23)
  double ransac_px = 3.0;     // cv::findHomography's default reprojection threshold
  int executions = 1000;      // drawn executions of each plan (the gap's interval shrinks as 1 / sqrt)
  /// Names the bad field.
  Status Validate() const;
};

/// What the camera gives at every viewpoint of a world.
struct WorldPerception {
  std::vector<int> successes;   // per viewpoint: views in which the target was identified
  std::vector<int> candidates;  // per viewpoint: views with at least one candidate blob
  std::vector<int> false_ids;   // per viewpoint: identifications off the target's pixels
  int views = 0;                // views per viewpoint
  double P(int viewpoint) const { return views > 0 ? double(successes[viewpoint]) / views : 0.0; }
};

/// A plan's route executed `executions` times: objects found per execution, where viewpoint v of the
/// route finds its object with probability perception.P(v), draws u ~ U(0, 1) per (execution,
/// viewpoint) from Rng(draw_seed) for every viewpoint of the world (common draws across planners).
struct Execution {
  double found_mean = 0.0;
  double found_sd = 0.0;        // sample sd over the executions
  double found_expected = 0.0;  // sum of P(v) over the route
  double all_found = 0.0;       // share of executions that find every planned object
  double p_route_mean = 0.0;    // mean P(v) over the route's viewpoints (0 for an empty route)
};
Execution ExecuteRoute(const std::vector<int>& route, const WorldPerception& perception, int executions,
                       uint64_t draw_seed);

/// Perceptions of the run's worlds, computed once: the trials of a world wait for it, and the threads
/// that need a world at the same time share its viewpoints (each takes the next one nobody has taken).
/// Get renders and identifies every viewpoint's views of `world` (made into a building with
/// `building`); view k at viewpoint v is jittered by StreamSeed(seed, world_id, "jitter/<v>/<k>"), so
/// the result does not depend on which thread took which viewpoint. Polls context.stop() every view.
class PerceptionCache {
 public:
  PerceptionCache();
  ~PerceptionCache();
  Result<std::shared_ptr<const WorldPerception>> Get(const search_worlds::SearchWorld& world,
                                                     const search_worlds::SearchBuildingParams& building,
                                                     const PerceptionParams& p, uint64_t seed,
                                                     const std::string& world_id, WorkerContext& context) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace perceptbench::experiments::p09
