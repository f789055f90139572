// The per-frame time columns of the sequence families (sequence_odometry, p10_rgbd_mcl): the method's
// own time (its steps' stage sums), the whole loop's (rendering included) and each stage's, per frame.
#pragma once

#include <vector>

#include "experiments/families/kit/row_schema.h"
#include "methods/api/stage_times.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// The columns to fill, declared by the family's schema.
struct PerFrameTimeFields {
  const TimingField* method;                // the method's stage times per frame
  const TimingField* frame;                 // the loop's wall time per frame
  const KeyedField<TimingField>* stage;     // "stage.<name>" per frame
};

/// Sets the fields from the steps' stage times and the loop's wall time over `steps.size()` frames
/// (at least 1).
void SetPerFrameTimes(const std::vector<StageTimes>& steps, double loop_ms, const PerFrameTimeFields& fields,
                      reports::ResultRow* row);

}  // namespace perceptbench::experiments::kit
