// Internals of the "p10_rgbd_mcl" family (p10_rgbd_mcl.h): its params and planned runs, its row
// schema and the report, shared by the params reader (p10_params.cpp), the trials (p10_rgbd_mcl.cpp)
// and the report (p10_aggregate.cpp).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/trajectory.h"
#include "datasets/mesh.h"
#include "datasets/trajectories/visual_odometry_model.h"
#include "datasets/worlds/building.h"
#include "datasets/worlds/routes.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/spec/experiment_spec.h"
#include "renderers/sequences/rendered_sequence.h"
#include "reports/result_model.h"

namespace perceptbench {
struct Registries;
}
namespace perceptbench::experiments {
class WorkerContext;
}

namespace perceptbench::experiments::p10mcl {

/// One platform's run of Table I (runs[i]).
struct RunSpec {
  std::string name;                  // trial id "run=<name>/seed=<k>", the rows' group
  std::string platform;              // Table I's "Platform" column
  std::vector<std::string> path;     // waypoint letters, Table I's "Path" ("ACDBC")
  worlds::RouteParams route;         // datasets/worlds/routes.h, with the family's 10 Hz
  VisualOdometryNoiseParams vo;      // the simulated odometer and its outages
  // Instead of the simulated odometer: a registered OdometryEstimator run frame to frame on the
  // rendered frames (opencv_rgbd_odometry: cv::rgbd::RgbdICPOdometry); a failed step is an outage.
  std::optional<MethodSpec> vo_method;
  int frames = 0;                    // the first N poses of the route; 0 = all
};

/// A run generated at planning time: the camera's true trajectory and its lighting.
struct PlannedRun {
  Trajectory T_world_camera;
  std::vector<LightingParams> lighting;
};

struct MclFamilyParams {
  worlds::BuildingParams building;  // one building for every run (the paper: one floor of Stata)
  uint64_t building_seed = 1;
  int floor = 0;
  std::map<std::string, int> waypoints;  // letter -> room id on `floor` (the paper's Fig. 2 letters)
  std::vector<RunSpec> runs;
  int seeds = 10;  // trials per run: sensor noise, odometer noise and filter draws differ, the path not
  RenderedSequenceParams sensor;  // intrinsics from `camera`; Kinect max_range_m 8 (issue 24)
  // Not in the paper ("p(A_0) is assumed known"): the initial belief is a Gaussian around the true
  // first pose with these sigmas, drawn once per trial (the filter's mean starts there, not at the
  // truth). 0.3 m / 10 deg: the accuracy of a person placing the robot on a floor plan by hand.
  double initial_sigma_xy_m = 0.3;
  double initial_sigma_yaw_deg = 10.0;
  double within_m = 0.5;           // "time within": the fraction of frames with error <= this (Table I's 0.5 m scale)
  double divergence_m = 3.0;       // diverged: error > divergence_m ...
  double divergence_s = 5.0;       // ... for divergence_s without a break (issue 24)
  double claim_rms_m = 1.0;        // "of the order of 50 cm": the claim's bound, twice 0.5 m
  int plot_size_px = 640;          // the top-down plot of each run's first seed
  std::vector<MethodSpec> methods;
};

/// Builds the building once (shared by every run).
Result<std::shared_ptr<const worlds::Building>> PlanBuilding(const MclFamilyParams& p);
/// The run's route through its waypoints (MakeRoute, stream StreamSeed(seed, "path=<letters>/route=<route
/// params as JSON>", "route")), cut at `frames`. Errors name the failing key ("path: ...", "route: ...", "frames: ...").
Result<PlannedRun> PlanRun(const worlds::Building& building, const MclFamilyParams& p, const RunSpec& run,
                           uint64_t seed);

/// The run's frames as a rendered sequence (the building, the planned trajectory and lighting, the
/// route's mount; streams seeded by (seed, trial_id)), drawn by the worker's renderer and cache.
Result<std::unique_ptr<RenderedSequence>> RenderRun(std::shared_ptr<const worlds::Building> building,
                                                    const PlannedRun& planned, const RunSpec& run,
                                                    const MclFamilyParams& p, uint64_t seed,
                                                    const std::string& trial_id, WorkerContext& context);

/// The blocks of ReadMclParams, for the families that share them (p10_planar_map): building,
/// building_seed, floor, waypoints; camera, sensor, seeds, initial, errors, plots; runs.
Status ReadWorld(const ConfigNode& root, MclFamilyParams* p);
Status ReadSensorAndFilter(const ConfigNode& root, MclFamilyParams* p);
Status ReadRuns(const ConfigNode& root, uint64_t seed, const Registries& registries, MclFamilyParams* p);

/// Reads and validates the family's keys; every method is created once, the building built and every
/// run planned, so bad input fails before any work. Errors name file:line:col.
Status ReadMclParams(const ExperimentSpec& spec, const Registries& registries, MclFamilyParams* p);

/// The planar errors of a run against the base's truth (no alignment: the map's frame).
struct PlanarErrors {
  double rms_m = 0.0, mean_m = 0.0, max_m = 0.0, final_m = 0.0;
  double yaw_rms_deg = 0.0;
  double within_fraction = 0.0;  // frames with error <= within_m
  bool diverged = false;         // error > divergence_m for at least divergence_s
  double longest_over_s = 0.0;   // the longest stretch with error > divergence_m
};
/// REQUIRES: truth and estimate index-aligned, same size >= 1 (xy metres, yaw radians; times in
/// seconds for the divergence stretch).
PlanarErrors ComputePlanarErrors(const std::vector<double>& times_s, const std::vector<Eigen::Vector3d>& truth,
                                 const std::vector<Eigen::Vector3d>& estimate, const MclFamilyParams& p);

/// Every column of the family's rows.
struct MclRows {
  MclRows();
  kit::RowSchema schema;
  kit::LabelField method_name, group, platform, path, estimate_tum, plot;
  kit::ValueField seed, frames, duration_s, distance_m, rms_2d_m, mean_2d_m, max_2d_m, final_2d_m, yaw_rms_deg,
      within_fraction, diverged, longest_over_s, failed_frames, vo_outage_frames, no_depth_frames, mean_points,
      mean_planes, resampled_fraction, mean_effective_particles, floor_found_fraction;
  kit::TimingField method_ms_per_frame, frame_ms_per_frame;
  kit::KeyedField<kit::TimingField> stage;  // "stage.<name>": the method's stage times per frame
};

/// The family's row fields (built once).
const MclRows& Rows();

/// Every metric name AggregateMclRows reports.
std::vector<std::string> MclMetricNames(const MclFamilyParams& p);

/// Metrics, Table I beside the paper, the claims table and the report's claims.
Status AggregateMclRows(const std::vector<reports::ResultRow>& rows, const MclFamilyParams& p,
                        const ExperimentSpec& spec, reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p10mcl
