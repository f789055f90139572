#include "methods/api/sequence_runs.h"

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

SearchEpisode RunSearchEpisode(ActiveSearcher& searcher, SearchWorld& world, const SearchTask& task,
                               size_t max_actions) {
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
    episode.observations.push_back(world.Act(decision.action));
    ++episode.views;
    episode.path_length_m += episode.observations.back().travelled_m;
  }
  episode.summary = searcher.End();
  return episode;
}

}  // namespace perceptbench
