// Task family "surface_reconstruction" (paper p14, Mueller, Hochgeschwender, Ploeger: surface
// reconstruction with a modified Growing Neural Gas). Any registered SurfaceReconstructor
// (methods/api/surface_reconstructor.h) on single partial views of procedural objects: render one view
// per instance (OSMesa, cached), apply the Kinect v1 noise model, optionally add isotropic 3D noise
// (the swept "noise level"), keep at most `max_points` points (the paper: "not more than 1000"), and
// reconstruct. Every row records the method's own traces (p14: eps(G) per epoch, Eq. 1) at chosen
// epochs, the network size, the run time and, when enabled, ground-truth scores against the true mesh's
// visible part (surface_metrics.h) and an off-screen picture of the result (renderers/views/graph_picture.h),
// written as a per-trial artifact (WorkerContext::WriteArtifact) and named in the row's `picture` column.
//
// p14 Fig. 4 (a method param over values) is protocol.sweep (experiments/protocols/protocol.h) on
// methods[0].params.max_epochs: one variant per value, each aggregated here, the curves drawn there.
//
// Experiment keys (besides the common ones):
//   dataset: {kind: procedural, categories: [...], instances_per_category: N}
//            | {kind: mesh_folder, path: FOLDER}   categories from models.yaml, instances = their models
//   view: {kind: yaw_ring, count, elevation_deg, radius_m}   instance v uses view v % count
//   camera: {width, height}           max_points: 1000
//   noise: {model: none|kinect|gaussian, sigma_mm, added_sigma_mm: [..]}   added_sigma_mm = trial dimension
//   trace_epochs: [..]                epochs (1-based) at which traces are recorded into rows
//   ground_truth: {enabled, coverage_tolerance_mm, sample_spacing_mm}
//   pictures: {methods: [labels], width, height, yaw_deg, points}
//   methods: [{name, label, params}]  label (default name) is the row's method column, so one method
//                                     can run with two parameter sets (p14 Fig. 5)
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanSurfaceReconstruction(const ExperimentSpec& spec,
                                                                     const FamilyContext& context);

}  // namespace perceptbench::experiments
