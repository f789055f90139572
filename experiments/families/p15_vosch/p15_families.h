// Task families of paper p15 (Kanezaki, Marton, Rusu et al., VOSCH / ConVOSCH with LSM and SVM):
//   p15_synthetic_noise   Fig. 4: 7 shapes x 7 colours, whole-shape clouds, one training example each,
//                         test examples at Gaussian noise levels, with and without random rotations.
//   p15_turntable         Table II: a database of objects on a turntable every 15 degrees (partial
//                         Kinect views); training accuracy and leave-one-out accuracy.
//   p15_novel_views       Table III: table-top scenes from three viewpoints in five conditions, objects
//                         segmented by dominant plane + Euclidean clustering, classified by the database.
//   p15_descriptor_timing Table I: descriptor estimation time per point / per object, classification time.
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP15SyntheticNoise(const ExperimentSpec& spec,
                                                                 const FamilyContext& context);
Result<std::unique_ptr<PlannedExperiment>> PlanP15Turntable(const ExperimentSpec& spec, const FamilyContext& context);
Result<std::unique_ptr<PlannedExperiment>> PlanP15NovelViews(const ExperimentSpec& spec, const FamilyContext& context);
Result<std::unique_ptr<PlannedExperiment>> PlanP15DescriptorTiming(const ExperimentSpec& spec,
                                                                   const FamilyContext& context);

}  // namespace perceptbench::experiments
