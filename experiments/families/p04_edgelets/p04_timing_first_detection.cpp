// Fig. 10 of the "p04_edgelet_timing" report (first_detection): per target and library size the share of searches that
// found the target, the mean time and pairs until the first correct detection, the library's entries and MB, the ratio
// of the largest library's time to the smallest's with its interval and the paper's claim (1.7-2.7x for 10x).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "experiments/families/kit/claims.h"
#include "experiments/families/p04_edgelets/p04_timing_report.h"

namespace perceptbench::experiments::p04 {

using reports::Direction;

namespace {

struct SizeStats {
  int k = 0, runs = 0, found = 0;
  double entries = NAN, mb = NAN, edgelets_ms = NAN;
  std::optional<kit::FieldSummary> ms, pairs;
  std::optional<kit::FieldSummary> whole_ms, whole_pairs;  // every search, found or not: until its stop or end
  std::vector<double> ms_samples;
};

SizeStats StatsOf(const kit::RowRefs& rows, int k) {
  const P04TimingRows& f = TimingRows();
  SizeStats s;
  s.k = k;
  s.runs = int(rows.size());
  const kit::RowRefs found = kit::Where(rows, f.found, 1.0);
  s.found = int(found.size());
  if (!rows.empty())
    s.entries = f.library_entries.Get(*rows[0]).value_or(NAN), s.mb = f.library_mb.Get(*rows[0]).value_or(NAN);
  if (auto e = kit::Summarize(rows, f.edgelets_ms)) s.edgelets_ms = e->mean;
  s.ms = kit::Summarize(found, f.search_to_first_ms);
  s.pairs = kit::Summarize(found, f.pairs_to_first);
  s.ms_samples = kit::Collect(found, f.search_to_first_ms);
  s.whole_ms = kit::Summarize(rows, f.search_ms);
  s.whole_pairs = kit::Summarize(rows, f.pairs_tried);
  return s;
}

/// "the largest library costs at most `bound` times the smallest's": the ratio's interval against the bound.
reports::Claim RatioClaim(const std::string& id, const std::string& what, const SizeStats& lo, const SizeStats& hi,
                          const std::optional<kit::FieldSummary>& a, const std::optional<kit::FieldSummary>& b,
                          double bound) {
  reports::Claim c;
  c.id = id;
  c.statement = "Sec. IV-C, Fig. 10: " + std::to_string(hi.k / std::max(lo.k, 1)) + "x the library (" +
                std::to_string(lo.k) + " -> " + std::to_string(hi.k) + " objects) costs at most " + TimingNum(bound, 1) +
                "x the " + what +
                " to the first correct detection (the paper: 1.7-2.7x; near-linear "
                "growth refutes it)";
  c.unit = "ratio";
  std::optional<RatioEstimate> r;
  if (a && b) r = RatioOfMeans(b->mean, b->sd, b->n, a->mean, a->sd, a->n);
  if (!r) {
    c.verdict = reports::ClaimVerdict::kInconclusive;
    c.evidence = "found in " + std::to_string(lo.found) + " / " + std::to_string(lo.runs) + " and " +
                 std::to_string(hi.found) + " / " + std::to_string(hi.runs) + " searches: too few for a ratio";
    return c;
  }
  c.verdict = kit::VerdictFromInterval(r->low - bound, r->high - bound,
                                       /*above=*/false);
  c.deciding_value = r->ratio, c.interval_low = r->low, c.interval_high = r->high;
  c.evidence = "mean " + what + " " + TimingNum(b->mean, 2) + " (" + std::to_string(hi.k) +
               " objects, n = " + std::to_string(b->n) + ") / " + TimingNum(a->mean, 2) + " (" + std::to_string(lo.k) +
               ", n = " + std::to_string(a->n) + ") = " + TimingNum(r->ratio, 2) + "x, 95 % [" + TimingNum(r->low, 2) + ", " +
               TimingNum(r->high, 2) + "] (delta method on the log ratio)";
  return c;
}

}  // namespace

Status AggregateFirstDetection(const kit::RowRefs& ok, const P04TimingParams& p, reports::ExperimentReport* report) {
  const P04TimingRows& f = TimingRows();
  kit::MetricSink sink(report);
  reports::Table table{
      "fig10",
      "Fig. 10: time and pairs to the first correct detection against the "
      "library size",
      {"target", "library_objects", "library_entries", "library_mb", "searches", "found", "search_to_first_ms_mean",
       "search_to_first_ms_sd", "pairs_to_first_mean", "pairs_to_first_sd", "edgelets_ms_mean", "search_ms_mean_all",
       "pairs_tried_mean_all"},
      {}};
  reports::LineChartFigure time_chart{
      "fig10_time", "Fig. 10: mean search time to the first correct detection", "objects in the library", "ms", {}, {}};
  reports::LineChartFigure pairs_chart{"fig10_pairs",
                                       "Fig. 10 (machine-independent): pairs "
                                       "tried to the first correct detection",
                                       "objects in the library",
                                       "pairs",
                                       {},
                                       {}};
  reports::LineChartFigure size_chart{"fig10_library", "Library size", "objects in the library", "MB", {}, {}};
  std::map<int, std::vector<double>> mb_by_size;
  for (const std::string& target : p.targets) {
    const kit::RowRefs mine = kit::Where(ok, f.focus, target);
    std::vector<SizeStats> stats;
    reports::LineSeries ts{target, {}, {}}, ps{target, {}, {}};
    for (int k : p.library_sizes) {
      SizeStats s = StatsOf(WhereSize(mine, k), k);
      table.rows.push_back({target, std::to_string(k), TimingNum(s.entries, 0), TimingNum(s.mb, 3), std::to_string(s.runs),
                            std::to_string(s.found), TimingNum(s.ms ? s.ms->mean : NAN, 2), TimingNum(s.ms ? s.ms->sd : NAN, 2),
                            TimingNum(s.pairs ? s.pairs->mean : NAN, 1), TimingNum(s.pairs ? s.pairs->sd : NAN, 1),
                            TimingNum(s.edgelets_ms, 2), TimingNum(s.whole_ms ? s.whole_ms->mean : NAN, 2),
                            TimingNum(s.whole_pairs ? s.whole_pairs->mean : NAN, 1)});
      const std::string suffix = "/" + target + "/" + SizeLabel(k);
      if (s.runs > 0) sink.Add("found_share" + suffix, double(s.found) / s.runs, Direction::kHigherIsBetter);
      if (s.ms) {
        sink.AddMeanTiming("search_to_first_ms_mean" + suffix, s.ms_samples);
        ts.x.push_back(k), ts.y.push_back(s.ms->mean);
      }
      if (s.pairs) {
        sink.Add("pairs_to_first_mean" + suffix, s.pairs->mean, Direction::kLowerIsBetter);
        ps.x.push_back(k), ps.y.push_back(s.pairs->mean);
      }
      if (s.whole_pairs) sink.Add("pairs_tried_mean_all" + suffix, s.whole_pairs->mean, Direction::kLowerIsBetter);
      if (!std::isnan(s.mb)) mb_by_size[k].push_back(s.mb);
      stats.push_back(std::move(s));
    }
    time_chart.series.push_back(std::move(ts));
    pairs_chart.series.push_back(std::move(ps));
    if (stats.size() < 2) continue;
    const SizeStats& lo = stats.front();
    const SizeStats& hi = stats.back();
    reports::Claim time = RatioClaim("time_ratio_at_most_2_7_" + target, "search time", lo, hi, lo.ms, hi.ms, 2.7);
    reports::Claim pairs =
        RatioClaim("pairs_ratio_at_most_2_7_" + target, "pairs tried", lo, hi, lo.pairs, hi.pairs, 2.7);
    // Always reported (NaN without a ratio), so the paper's rows always find them.
    sink.AddTiming("time_ratio/" + target, time.deciding_value.value_or(NAN), Direction::kLowerIsBetter);
    sink.Add("pairs_ratio/" + target, pairs.deciding_value.value_or(NAN), Direction::kLowerIsBetter);
    report->claims.push_back(std::move(time));
    report->claims.push_back(std::move(pairs));
    // Beyond the paper: the cost of a whole search of the image (found or not) against the library size, the
    // quantity left when few searches find the target.
    const auto whole = lo.whole_ms && hi.whole_ms ? RatioOfMeans(hi.whole_ms->mean, hi.whole_ms->sd, hi.whole_ms->n,
                                                                 lo.whole_ms->mean, lo.whole_ms->sd, lo.whole_ms->n)
                                                  : std::nullopt;
    sink.AddTiming("search_ms_ratio_all/" + target, whole ? whole->ratio : NAN, Direction::kLowerIsBetter);
    const double pairs_all = lo.whole_pairs && hi.whole_pairs && lo.whole_pairs->mean > 0
                                 ? hi.whole_pairs->mean / lo.whole_pairs->mean
                                 : NAN;
    sink.Add("pairs_tried_ratio_all/" + target, pairs_all, Direction::kLowerIsBetter);
  }
  reports::LineSeries mb{"mean over targets", {}, {}};
  for (const auto& [k, values] : mb_by_size) {
    double sum = 0;
    for (double v : values) sum += v;
    sink.Add("library_mb/" + SizeLabel(k), sum / values.size(), Direction::kLowerIsBetter);
    mb.x.push_back(k), mb.y.push_back(sum / values.size());
  }
  size_chart.series.push_back(std::move(mb));
  report->tables.push_back(std::move(table));
  report->line_charts.push_back(std::move(time_chart));
  report->line_charts.push_back(std::move(pairs_chart));
  report->line_charts.push_back(std::move(size_chart));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p04
