// Task family "p03_lidar_classification" (paper p03, "Can a 3D classifier be trained without field
// samples?", Sec. V): 7-class classification of LIDAR segments by any registered ObjectClassifier,
// trained either on the field segments of the other folds (Sec. V-B) or on templates scanned from CAD
// models (Sec. V-C), tested on every field segment by stratified 4-fold cross-validation.
//
// Trial ids: "[train=<condition>/]fold=<k>/segment=<label>_<NNN>", plus "real=<name>" for the real
// clouds of the sanity check. The condition prefix appears only when the experiment has several
// training conditions (the domain-gap sweep: "field" and "cad_gap<g>").
//
// Experiment file keys (all validated; see experiments/p03_lidar_templates/*.yaml):
//   field:    class_counts {class: n}, min_distance_m, max_distance_m, shape_variety,
//             range_noise_sigma_m, min_segment_points, scan_spacing_m, sensor_height_m
//   cad:      templates {class: {models, views}}, distance_m, dense_step_deg, voxel_m, style_bias,
//             gap {shape, density, noise}
//   evaluation: training field|cad, folds (default 4; stratified, seeded; not the runner's generic
//             protocol.folds, which would regenerate the data per fold)
//   sweep:    (optional) gap [g...], components [shape, density, noise], field_reference (bool)
//   methods:  [{name, label, params}]  (label: the row/column name, default = name)
//   tables:   [{kind: confusion|accuracy_grid|times|time_ratio|template_counts|class_counts, ...}]
//             with the paper's matrices and counts (experiments/spec ReadPublishedMatrix); a confusion
//             table's paper accuracy is the paper.published value of metric accuracy/<method>
//   real_clouds: (optional) [{name: car6, label: car}] from the PCL test-cloud catalogue
//
// Files: p03_family.h (params, row schema, report input), p03_params.cpp (the keys above),
// p03_lidar_family.cpp (planning and trials), p03_aggregate.cpp + p03_paper_tables.cpp (the report),
// lidar_segments.cpp + urban_models.cpp (the stand-in data).
#pragma once

#include <memory>

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP03LidarClassification(const ExperimentSpec& spec,
                                                                      const FamilyContext& context);

}  // namespace perceptbench::experiments
