// Task family "sequence_odometry" (issue 14, "Sanity experiment"): any registered OdometryEstimator
// (methods/api/odometry_estimator.h) on Kinect v1 RGB-D sequences rendered along routes through
// procedural buildings (renderers/sequences/rendered_sequence.h). Per trial one sequence; per (trial,
// method) one fresh estimator fed every frame (RunOdometry, methods/api/sequence_runs.h), then the TUM
// benchmark's ATE (SE(3) Umeyama alignment) and RPE over one frame and over one second
// (experiments/evaluators/trajectory_metrics.h), the method's time per frame, failed frames counted,
// the estimated and true trajectories as TUM files and a top-down plot as per-trial artifacts.
//
// Experiment keys (besides the common ones):
//   sequences: [{name, building: {BuildingParams}, building_seed, floor, tour_rooms,
//                route: {RouteParams}, frames}]
//       building: datasets/worlds/building_params.h fields; route: datasets/worlds/routes.h fields
//       (loop + laps for a loop, hand_held for a hand-held walk); tour_rooms: the first N rooms of the
//       floor's tour (RoomTour, the corridor first; 0 = all); frames: the first N poses (0 = all)
//   camera: {width, height}          Kinect v1 intrinsics scaled to the size
//   noise: {model: kinect|none}
//   rpe: {delta_s}                   the RPE interval in seconds (besides one frame)
//   plots: {size_px, error_samples}  plot's long side; frames sampled for the error-over-time chart
//   methods: [{name, label, params}] from the odometry registry
//   claims: [{id, statement, better, than: [labels], tours: all|manhattan|quasi}]  final heading
//                                    drift of `better` below each of `than`'s over the sequences whose
//                                    building has square walls (manhattan), walls at another angle
//                                    (quasi) or all
// Every sequence's building and route are generated when planning: a bad key fails before any work.
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanSequenceOdometry(const ExperimentSpec& spec,
                                                                const FamilyContext& context);

}  // namespace perceptbench::experiments
