// Task family "p05_manhattan" (paper p05, Olufs and Vincze 2011, issue 21), Fig. 8: the Manhattan
// frame's mean error against the sampling budget K for the three scorers of Sec. III-A (RANSAC, MSAC,
// the paper's variant), over Kinect v1 sequences rendered along routes through procedural buildings
// (renderers/sequences/rendered_sequence.h), every `frame_step`-th frame processed.
//
// Per trial one sequence. Per processed frame: the noisy depth -> the paper's integral-image normals
// (methods/p05_manhattan/normals.h) -> for each of `seeds` sample sequences, every scorer's best
// hypothesis after each budget of one pass (p05::BestAtBudgets) -> ManhattanFrameError against the true
// frame (experiments/evaluators/manhattan_metrics.h): in a Manhattan building (walls axis-aligned)
// R_cam_world, the camera pose's rotation transposed; in a quasi-Manhattan one (building.
// cross_wall_angle_deg != 90) the view's dominant frame, the floor and the wall direction with most
// pixels of the render's exact normals (datasets/worlds/dominant_frame.h). One row per (trial, scorer)
// with the means over its (frame, seed) samples per budget. The report pools every tour (the paper's
// Fig. 8 is "for all tours") and, when a file has both kinds, gives the Manhattan and the quasi tours
// apart (metrics suffixed /manhattan and /quasi).
//
// Experiment keys (besides the common ones):
//   sequences: [{name, building, building_seed, floor, tour_rooms, route, frames}]  (as sequence_odometry)
//   frame_step: N                    every N-th pose of the route is processed (paper: every 4th)
//   camera: {width, height}          Kinect v1 intrinsics scaled to the size
//   noise: {model: kinect|none, max_range_m}
//   normals: {NormalParams}          methods/p05_manhattan/normals.h
//   msac: {threshold_deg, outlier_multiplier, min_n2_norm_m, min_valid_pixels}
//   budgets: [K, ...]                strictly ascending, >= 1
//   scorers: [ransac | msac | variant, ...]
//   seeds: N                         sample sequences per frame
//   share_deg: D                     the "share of samples within D degrees" column
//   clutter: {box_share, box: {OffAxisBoxParams}}   one off-axis box per processed frame at a share
//                                    of the image (datasets/worlds/clutter_boxes.h); rows then count
//                                    the samples nearer the box's frame than the room's, per budget
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP05Manhattan(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
