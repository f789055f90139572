#include "experiments/evaluators/search_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "experiments/evaluators/timing_stats.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Result<SearchSummary> SummarizeSearch(const std::vector<SearchEpisode>& episodes) {
  if (episodes.empty()) return InvalidInput("search: no episodes");
  SearchSummary out;
  out.episodes = episodes.size();
  double path = 0.0, spl = 0.0;
  std::vector<double> views;
  bool shortest_known = true;
  for (size_t i = 0; i < episodes.size(); ++i) {
    const SearchEpisode& e = episodes[i];
    const std::string where = "search: episode " + std::to_string(i);
    if (!std::isfinite(e.path_length_m) || e.path_length_m < 0) return InvalidInput(where + ": path_length_m must be >= 0");
    if (e.views < 0) return InvalidInput(where + ": views must be >= 0");
    shortest_known = shortest_known && e.shortest_path_m >= 0;
    if (!e.found) continue;
    ++out.successes;
    path += e.path_length_m;
    views.push_back(e.views);
    const double longer = std::max(e.path_length_m, e.shortest_path_m);
    spl += longer > 0 ? e.shortest_path_m / longer : 1.0;
  }
  out.success_rate = static_cast<double>(out.successes) / out.episodes;
  out.mean_path_length_m = out.successes ? path / out.successes : kNaN;
  double view_sum = 0.0;
  for (double v : views) view_sum += v;
  out.mean_views = out.successes ? view_sum / out.successes : kNaN;
  out.median_views = Median(views);
  out.spl = shortest_known ? spl / out.episodes : kNaN;
  return out;
}

double PathLength(const Trajectory& t) {
  double length = 0.0;
  for (size_t i = 1; i < t.size(); ++i) length += (t[i].translation - t[i - 1].translation).norm();
  return length;
}

}  // namespace perceptbench::evaluators
