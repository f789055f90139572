#include "methods/api/sequence_runs.h"

#include <chrono>

namespace perceptbench {
namespace {

// A step result for a frame the source could not produce.
template <class StepResult>
StepResult FailedFrame(FrameSource& source, size_t i, const Status& status) {
  StepResult step;
  step.index = i;
  step.status = status.WithContext(source.Name() + ": frame " + std::to_string(i));
  return step;
}

// Stopped() naming the frame the loop gives up before, or Ok.
Status CheckStop(const StopToken& stop, FrameSource& source, size_t i) {
  return stop.Check(source.Name() + ": frame " + std::to_string(i) + " of " + std::to_string(source.size()));
}

}  // namespace

OdometryRun RunOdometry(OdometryEstimator& method, FrameSource& source, const OdometrySetup& setup,
                        const StopToken& stop) {
  OdometryRun run;
  run.begin = method.Begin(setup);
  if (!run.begin.ok()) return run;
  for (size_t i = 0; i < source.size(); ++i) {
    run.stopped = CheckStop(stop, source, i);
    if (!run.stopped.ok()) return run;
    Result<SequenceFrame> frame = source.Frame(i);
    run.steps.push_back(frame.ok() ? method.Step(frame.value())
                                   : FailedFrame<OdometryStepResult>(source, i, frame.status()));
  }
  run.result = method.End();
  return run;
}

LocalizationRun RunLocalization(Localizer& method, FrameSource& source, const LocalizationSetup& setup,
                                const StopToken& stop) {
  LocalizationRun run;
  run.begin = method.Begin(setup);
  if (!run.begin.ok()) return run;
  for (size_t i = 0; i < source.size(); ++i) {
    run.stopped = CheckStop(stop, source, i);
    if (!run.stopped.ok()) return run;
    Result<SequenceFrame> frame = source.Frame(i);
    run.steps.push_back(frame.ok() ? method.Step(frame.value())
                                   : FailedFrame<LocalizationStepResult>(source, i, frame.status()));
  }
  run.result = method.End();
  return run;
}

LockstepLocalizationRuns RunLocalizationLockstep(const std::vector<Localizer*>& methods, FrameSource& source,
                                                 const LocalizationSetup& setup, const StopToken& stop) {
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  LockstepLocalizationRuns out;
  out.runs.resize(methods.size());
  out.step_ms.assign(methods.size(), 0.0);
  for (size_t k = 0; k < methods.size(); ++k) out.runs[k].begin = methods[k]->Begin(setup);
  for (size_t i = 0; i < source.size(); ++i) {
    const Status stopped = CheckStop(stop, source, i);
    if (!stopped.ok()) {
      for (LocalizationRun& run : out.runs) run.stopped = stopped;
      return out;
    }
    const auto t0 = Clock::now();
    Result<SequenceFrame> frame = source.Frame(i);
    out.frame_ms += ms_since(t0);
    for (size_t k = 0; k < methods.size(); ++k) {
      if (!out.runs[k].begin.ok()) continue;
      const auto t1 = Clock::now();
      out.runs[k].steps.push_back(frame.ok() ? methods[k]->Step(frame.value())
                                             : FailedFrame<LocalizationStepResult>(source, i, frame.status()));
      out.step_ms[k] += ms_since(t1);
    }
  }
  for (size_t k = 0; k < methods.size(); ++k) {
    if (out.runs[k].begin.ok()) out.runs[k].result = methods[k]->End();
  }
  return out;
}

SearchEpisode RunSearchEpisode(ActiveSearcher& searcher, SearchWorld& world, const SearchTask& task,
                               size_t max_actions, const StopToken& stop) {
  SearchEpisode episode;
  episode.begin = searcher.Begin(task);
  if (!episode.begin.ok()) return episode;
  episode.observations.push_back(world.Start());
  while (true) {
    episode.decisions.push_back(searcher.Step(episode.observations.back()));
    const SearchDecision& decision = episode.decisions.back();
    if (!decision.status.ok()) break;
    const SearchAction::Kind kind = decision.action.kind;
    if (kind == SearchAction::Kind::kFound) {
      episode.claimed = true;
      break;
    }
    if (kind == SearchAction::Kind::kGiveUp) break;
    if (episode.views >= max_actions) {
      episode.budget_spent = true;
      break;
    }
    episode.stopped = stop.Check("search episode: world action " + std::to_string(episode.views + 1) + " of at most " +
                                 std::to_string(max_actions));
    if (!episode.stopped.ok()) return episode;
    episode.observations.push_back(world.Act(decision.action));
    ++episode.views;
    episode.path_length_m += episode.observations.back().travelled_m;
  }
  episode.summary = searcher.End();
  return episode;
}

}  // namespace perceptbench
