// Active object search metrics (issue 14, "Evaluators"; papers p09, p12): per episode whether the
// target was found, the path the sensor travelled and the views it took until found, summarised as
// the success rate, the mean path length and mean views of the successful episodes, and SPL (success
// weighted by path length, Anderson et al. 2018, "On Evaluation of Embodied Navigation Agents", eq. 1)
// where the shortest path to a view of the target is known.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench::evaluators {

struct SearchEpisode {
  bool found = false;
  double path_length_m = 0.0;  // travelled until found (or until the episode ended), >= 0
  int views = 0;               // views taken until found (the view that found it included), >= 0
  double shortest_path_m = -1.0;  // shortest path from the start to a view of the target; < 0 = unknown
};

struct SearchSummary {
  size_t episodes = 0;
  size_t successes = 0;
  double success_rate = 0.0;           // successes / episodes
  double mean_path_length_m = 0.0;     // over the successful episodes (NaN without one)
  double mean_views = 0.0;             // over the successful episodes (NaN without one)
  double median_views = 0.0;           // over the successful episodes (NaN without one)
  /// (1 / N) sum_i S_i l_i / max(p_i, l_i) over all N episodes, l the shortest and p the travelled path
  /// (a success with l = p = 0 counts 1); NaN when any episode's shortest path is unknown.
  double spl = 0.0;
};

/// The summary. InvalidInput for no episodes, a negative or non-finite path length, or negative views
/// (naming the episode index).
Result<SearchSummary> SummarizeSearch(const std::vector<SearchEpisode>& episodes);

/// Length of the polyline through the positions of `trajectory` (metres; 0 for fewer than 2 poses).
double PathLength(const Trajectory& trajectory);

}  // namespace perceptbench::evaluators
