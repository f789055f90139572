// Task family "p10_planar_map" (paper p10, Fallon and Leonard 2012, Sec. II; issue 24 Experiments 2):
// the planar map built by Algorithms 1 and 2 from Kinect frames rendered along a mapping run through
// the procedural building, with the camera's true poses (the paper's come from LIDAR SLAM). Per trial
// (run x seed: the Kinect noise differs): planes per frame (Algorithm 1), planes per submap
// (Algorithm 2 around centres every `submap_spacing_m` of the path), each submap plane matched to the
// building's true planes (normal and offset errors; an unmatched plane is clutter or a wrong plane),
// the map's bytes (methods/p10_rgbd_mcl/map_size.h's encoding) per m^2 of the floor's footprint, and
// an OctoMap of the same frames for comparison.
//
// Experiment keys: building, building_seed, floor, waypoints, runs (name, path, route, frames), seeds,
// camera, sensor as p10_rgbd_mcl (p10_rgbd_mcl.h), and
//   mapping: {frame_stride, submap_spacing_m, match_angle_deg, match_distance_m, octomap_resolution_m,
//             octomap_frame_stride, octomap_pixel_stride, extraction: {PlaneExtractionParams},
//             merging: {PlaneMergingParams}}
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP10PlanarMap(const ExperimentSpec& spec, const FamilyContext& context);

}  // namespace perceptbench::experiments
