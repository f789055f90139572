// Task family "p01_osd_segmentation" (paper p01 segmentation stage on real Kinect scenes, mOSD);
// see osd_segmentation.cpp for the scoring rules.
#pragma once

#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

Result<std::unique_ptr<PlannedExperiment>> PlanP01OsdSegmentation(const ExperimentSpec& spec,
                                                                  const FamilyContext& context);

}  // namespace perceptbench::experiments
