#include "experiments/families/kit/stage_times_per_frame.h"

#include <algorithm>

namespace perceptbench::experiments::kit {

void SetPerFrameTimes(const std::vector<StageTimes>& steps, double loop_ms, const PerFrameTimeFields& fields,
                      reports::ResultRow* row) {
  const double frames = double(std::max<size_t>(1, steps.size()));
  StageTimes stages;
  for (const StageTimes& step : steps) stages.Merge(step);
  fields.method->Set(row, stages.TotalMs() / frames);
  fields.frame->Set(row, loop_ms / frames);
  for (const auto& s : stages.stages) fields.stage->At("stage." + s.stage).Set(row, s.ms / frames);
}

}  // namespace perceptbench::experiments::kit
