// Figs. 6 and 8 of the "p04_edgelet_timing" report (budget): per library size and frame rate the recall and precision
// of the matches accepted within 1000 / f ms (line detector included), the frame rate at which recall falls below
// recall_level and the ratio of those rates (paper ~11 / 7), per object the searches that found it; the per-object
// clips' figures (p04_timing_clips.cpp) when the spec has clip_targets.
#include <cmath>
#include <map>
#include <optional>

#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/p04_edgelets/p04_timing_report.h"

namespace perceptbench::experiments::p04 {

using reports::Direction;
using reports::ResultRow;

namespace {

/// One library size at one frame rate: the matches accepted within the budget, over all searches.
struct BudgetCell {
  int searches = 0, targets = 0, hits = 0, detections = 0, false_detections = 0;
  std::map<std::string, std::pair<int, int>> found_runs;  // object -> (searches it was scored in, found in)
};

Status AddSearch(const ResultRow& r, double budget_ms, BudgetCell* cell) {
  PB_ASSIGN_OR_RETURN(const WithinBudget w, SearchWithin(r, budget_ms));
  ++cell->searches;
  cell->detections += w.detections;
  cell->false_detections += w.false_detections;
  for (size_t t = 0; t < w.truth.size(); ++t) {
    if (w.truth[t].ignored) continue;
    ++cell->targets;
    cell->hits += w.hit[t] ? 1 : 0;
    auto& runs = cell->found_runs[w.truth[t].label];
    ++runs.first;
    runs.second += w.hit[t] ? 1 : 0;
  }
  return Status::Ok();
}

/// The objects a clip shows as targets: the first clip_objects of the shared clip, or each per-object clip's.
std::vector<std::string> ClipObjects(const P04TimingParams& p) {
  if (!p.clip_targets.empty()) return p.clip_targets;
  return std::vector<std::string>(p.objects.begin(), p.objects.begin() + p.clip_objects);
}

std::string WithInterval(int successes, int n) {
  if (n == 0) return "-";
  const evaluators::Interval ci = evaluators::WilsonInterval(successes, n);
  return TimingNum(double(successes) / n) + " [" + TimingNum(ci.low) + ", " + TimingNum(ci.high) + "]";
}

}  // namespace

Status AggregateBudget(const kit::RowRefs& ok, const P04TimingParams& p, reports::ExperimentReport* report) {
  const P04TimingRows& f = TimingRows();
  kit::MetricSink sink(report);
  reports::Table table{"fig8",
                       "Fig. 8: recall and precision against the per-frame budget 1000 / f ms",
                       {"library_objects", "frame_rate", "budget_ms", "searches", "targets", "found", "recall [95 %]",
                        "detections", "precision [95 %]", "pairs_tried_mean", "budget_spent_share"},
                       {}};
  reports::Table objects{"found_runs",
                         "Searches in which each object was found (Fig. 6: 'detected in k out of "
                         "5 runs')",
                         {"library_objects", "frame_rate", "object", "searches", "found"},
                         {}};
  reports::LineChartFigure recall_chart{
      "fig8_recall", "Fig. 8: recall against the frame rate", "frames per second", "recall", {}, {}};
  reports::LineChartFigure precision_chart{
      "fig8_precision", "Fig. 8: precision against the frame rate", "frames per second", "precision", {}, {}};
  std::map<int, double> rate_at_level;
  for (int k : p.library_sizes) {
    const kit::RowRefs rows = WhereSize(ok, k);
    const auto pairs = kit::Summarize(rows, f.pairs_tried);
    const auto spent = kit::Summarize(rows, f.budget_spent);
    if (pairs) sink.Add("pairs_tried_mean/" + SizeLabel(k), pairs->mean, Direction::kLowerIsBetter);
    reports::LineSeries rs{SizeLabel(k), {}, {}}, ps{SizeLabel(k), {}, {}};
    std::vector<double> recalls;
    for (double rate : p.frame_rates) {
      const double budget = 1000.0 / rate;
      BudgetCell cell;
      for (const ResultRow* r : rows) PB_RETURN_IF_ERROR(AddSearch(*r, budget, &cell));
      const double recall = cell.targets ? double(cell.hits) / cell.targets : NAN;
      const int correct = cell.detections - cell.false_detections;
      const double precision = cell.detections ? double(correct) / cell.detections : NAN;
      recalls.push_back(recall);
      table.rows.push_back({std::to_string(k), RateLabel(rate), TimingNum(budget, 1), std::to_string(cell.searches),
                            std::to_string(cell.targets), std::to_string(cell.hits),
                            WithInterval(cell.hits, cell.targets), std::to_string(cell.detections),
                            WithInterval(correct, cell.detections), TimingNum(pairs ? pairs->mean : NAN, 0),
                            TimingNum(spent ? spent->mean : NAN, 2)});
      const std::string suffix = "/" + SizeLabel(k) + "/fps=" + RateLabel(rate);
      if (!std::isnan(recall)) sink.AddTiming("recall" + suffix, recall, Direction::kHigherIsBetter);
      if (!std::isnan(precision)) sink.AddTiming("precision" + suffix, precision, Direction::kHigherIsBetter);
      if (!std::isnan(recall)) rs.x.push_back(rate), rs.y.push_back(recall);
      if (!std::isnan(precision)) ps.x.push_back(rate), ps.y.push_back(precision);
      for (const auto& [object, runs] : cell.found_runs) {
        objects.rows.push_back(
            {std::to_string(k), RateLabel(rate), object, std::to_string(runs.first), std::to_string(runs.second)});
      }
      // Every clip object's count (0 where never scored), so the paper's rows always find theirs.
      for (const std::string& object : ClipObjects(p)) {
        const auto it = cell.found_runs.find(object);
        sink.AddTiming("found_runs/" + object + suffix, it == cell.found_runs.end() ? 0 : it->second.second,
                       Direction::kHigherIsBetter);
      }
      for (const auto& c : p.recall_claims) {
        if (c.library_size != k || c.frame_rate != rate) continue;
        reports::Claim claim;
        claim.id = "recall_at_least_" + TimingNum(p.recall_level * 100, 0) + "pct_at_" + RateLabel(rate) + "fps_" +
                   SizeLabel(k).substr(8) + "_objects";
        claim.statement = "Sec. IV-B, Fig. 8: above " + TimingNum(p.recall_level * 100, 0) + " % recall at about " +
                          RateLabel(rate) + " fps (" + TimingNum(budget, 0) + " ms a frame) searching for " + std::to_string(k) +
                          " object(s)";
        claim.unit = "recall";
        const evaluators::Interval ci = evaluators::WilsonInterval(cell.hits, cell.targets);
        claim.verdict = kit::VerdictFromInterval(ci.low - p.recall_level, ci.high - p.recall_level, /*above=*/true);
        claim.deciding_value = recall, claim.interval_low = ci.low, claim.interval_high = ci.high;
        claim.evidence = std::to_string(cell.hits) + " of " + std::to_string(cell.targets) + " targets found within " +
                         TimingNum(budget, 1) + " ms (Wilson 95 %); the paper's laptop, ours this machine";
        report->claims.push_back(std::move(claim));
      }
    }
    recall_chart.series.push_back(std::move(rs));
    precision_chart.series.push_back(std::move(ps));
    // Always reported (NaN when recall never reaches the level), so the paper's rows always find them.
    const std::optional<double> at = FrameRateAtRecall(p.frame_rates, recalls, p.recall_level);
    rate_at_level[k] = at.value_or(NAN);
    sink.AddTiming("fps_at_recall/" + SizeLabel(k), at.value_or(NAN), Direction::kHigherIsBetter);
    sink.AddTiming("ms_at_recall/" + SizeLabel(k), at ? 1000.0 / *at : NAN, Direction::kLowerIsBetter);
  }
  if (!p.clip_targets.empty()) PB_RETURN_IF_ERROR(AddGaps(ok, p, &sink, report));
  // Fig. 11's clutter claim only where clutter grows over the clip (add_distractors); Fig. 9's clips hold it fixed.
  if (!p.clip_targets.empty() && p.add_distractors) PB_RETURN_IF_ERROR(AddClutter(ok, p, &sink, report));
  if (rate_at_level.size() >= 2) {
    // Sec. IV-B: 11 fps with one object vs 7 fps with ten, ~1.6: the smallest library's rate over the largest's.
    sink.AddTiming("budget_ratio", rate_at_level.begin()->second / rate_at_level.rbegin()->second,
                   Direction::kLowerIsBetter);
  }
  report->tables.push_back(std::move(table));
  report->tables.push_back(std::move(objects));
  report->line_charts.push_back(std::move(recall_chart));
  report->line_charts.push_back(std::move(precision_chart));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p04
