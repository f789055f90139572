// The trial loops of the sequence families, written once: Begin, Step over a FrameSource (or an
// episode against a SearchWorld), End. A frame the source cannot produce is a failed step (its
// status names the frame) and the loop goes on (DESIGN.md: one bad frame is a failed row). A stop
// request (`stop`, the trial's WorkerContext::stop()) is checked before every frame: the loop ends
// there, End is not called, and the run's `stopped` says so (the family fails its row with it, and the
// runner does not keep a trial cut short that way).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "datasets/core/sequence.h"
#include "datasets/core/stop_token.h"
#include "methods/api/active_searcher.h"
#include "methods/api/localizer.h"
#include "methods/api/odometry_estimator.h"

namespace perceptbench {

/// Every step's result and End's.
struct OdometryRun {
  Status begin;    // Begin's status; when not ok, no step ran
  Status stopped;  // Stopped() when a stop request ended the loop before the last frame (no End then)
  std::vector<OdometryStepResult> steps;
  OdometryResult result;
};
OdometryRun RunOdometry(OdometryEstimator& method, FrameSource& source, const OdometrySetup& setup,
                        const StopToken& stop = StopToken());

struct LocalizationRun {
  Status begin;
  Status stopped;  // as OdometryRun::stopped
  std::vector<LocalizationStepResult> steps;
  LocalizationResult result;
};
LocalizationRun RunLocalization(Localizer& method, FrameSource& source, const LocalizationSetup& setup,
                                const StopToken& stop = StopToken());

/// One episode: every observation the searcher saw and every action it chose, index-aligned
/// (decisions[i] answers observations[i]).
struct SearchEpisode {
  Status begin;
  std::vector<SearchObservation> observations;
  std::vector<SearchDecision> decisions;
  SearchSummary summary;
  bool claimed = false;       // the last decision was kFound (the evaluator checks it against the truth)
  bool budget_spent = false;  // stopped after max_actions world actions
  size_t views = 0;           // world actions of kind kView or kGoToRoom carried out
  double path_length_m = 0.0; // sum of SearchObservation::travelled_m
};
/// Runs searcher and world for at most `max_actions` world actions (the searcher's decision after the
/// last one is still asked for, so it may claim "found"). A decision with a non-ok status ends the episode.
SearchEpisode RunSearchEpisode(ActiveSearcher& searcher, SearchWorld& world, const SearchTask& task,
                               size_t max_actions);

}  // namespace perceptbench
