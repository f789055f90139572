// Task family "p10_rgbd_mcl" (paper p10, Fallon and Leonard 2012: RGB-D Monte Carlo localization in a
// planar building model, Table I). Any registered Localizer (methods/api/localizer.h) on Kinect v1
// RGB-D sequences rendered along each platform's waypoint path through one procedural building
// (renderers/sequences/rendered_sequence.h), with simulated visual odometry (the labelled substitute
// for FOVIS, datasets/trajectories/visual_odometry_model.h: the paper's 0.08 m/s mean velocity error
// and outage intervals) on every frame. The map is the building's planes-only model (walls, floors,
// ceilings; no furniture: the clutter the paper leaves out of its map). Each run is repeated over
// `seeds` trials (Kinect noise, odometer noise, the initial belief and the filter's draws differ; the
// path does not), and every row holds the 2D errors of the method's estimate against the base's exact
// truth (the paper's reference is LIDAR SLAM): RMS, mean, max, final, the fraction of time within
// `within_m`, divergence (error > divergence_m for divergence_s), and the method's time per frame.
//
// Experiment keys (besides the common ones):
//   building: {BuildingParams}   building_seed: N   floor: N
//   waypoints: {A: room id, ...}      the path letters (the paper's Fig. 2), rooms of `floor`
//   runs: [{name, platform, path: "ACDBC", route: {RouteParams}, vo: {VisualOdometryNoiseParams}, frames}]
//         route.sensor_rate_hz defaults to 10 (Sec. III-B: dT = 0.1 s)
//   seeds: N                          trials per run ("run=<name>/seed=<k>")
//   camera: {width, height}           sensor: {RenderedSequenceParams}  (Kinect max_range_m 8)
//   initial: {sigma_xy_m, sigma_yaw_deg}   the initial belief's spread around the true first pose
//   errors: {within_m, divergence_m, divergence_s, claim_rms_m}
//   plots: {size_px}
//   methods: [{name, label, params}]  localizers (p10_mcl_planes, p10_vo_only)
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP10RgbdMcl(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
