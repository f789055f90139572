// The report of the "p04_edgelet_timing" family. first_detection (Fig. 10): per target and library size the share of
// searches that found the target, the mean time and pairs until the first correct detection, the library's entries and
// MB, the ratio of the largest library's time to the smallest's with its interval and the paper's claim (1.7-2.7x for
// 10x). budget (Figs. 6, 8): per library size and frame rate the recall and precision of the matches accepted within
// 1000 / f ms (line detector included), the frame rate at which recall falls below recall_level and the ratio of those
// rates (paper ~11 / 7), per object the searches that found it; with per-object clips the gaps between frames with a
// correct detection (Fig. 9) and success and time against the clutter share (Fig. 11).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p04_edgelets/p04_timing.h"
#include "experiments/families/p04_edgelets/p04_timing_rows.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p04 {

P04TimingRows::P04TimingRows()
    : focus(schema.Label("focus",
                         "the target (first_detection) or the frame's focus "
                         "object the library is built around")),
      library_key(schema.Label("library", "the library's objects, sorted, joined by '+'")),
      truth(schema.Label("truth", "the image's targets of the library's objects: 'label ignored;...'")),
      matches(schema.Label("matches",
                           "accepted matches in order: 'label truth "
                           "pairs_tried;...' (truth -1: false)")),
      clutter_share(schema.Value("clutter_share", "fraction", "Canny edge pixels off the targets / all (Fig. 11)")),
      shown_distractors(schema.Value("shown_distractors", "objects", "distractors rendered in the image")),
      library_objects(schema.Value("library_objects", "objects", "objects in the library")),
      library_views(schema.Value("library_views", "views", "training views in the library")),
      library_entries(schema.Value("library_entries", "entries", "library constellations over all kept paths")),
      library_mb(schema.Value("library_mb", "MB", "library payload (p04_timing.h, Footprint), 1e6 bytes")),
      frame(schema.Value("frame", "index", "clip frame (0 in first_detection)")),
      seed(schema.Value("seed", "index", "search seed index")),
      edgelets(schema.Value("edgelets", "edgelets", "edgelets of the image")),
      targets(schema.Value("targets", "objects", "scored targets of the library's objects in the image")),
      found(schema.Value("found", "0/1", "a correct detection was accepted (within the largest budget)")),
      pairs_to_first(schema.Value("pairs_to_first", "pairs", "pairs tried until the first correct detection")),
      pairs_tried(schema.Value("pairs_tried", "pairs", "pairs tried by the whole search")),
      budget_spent(schema.Value("budget_spent", "0/1", "the search ended on its budget")),
      wrong_before_first(
          schema.Value("wrong_before_first", "detections", "false detections before the first correct one")),
      edgelets_ms(schema.Timing("edgelets_ms", "line detector and edgelet cutting")),
      search_ms(schema.Timing("search_ms", "the search until it ended (budget, stop or every pair tried)")),
      search_to_first_ms(schema.Timing("search_to_first_ms", "search time until the first correct detection")),
      match_ms(schema.TimingFamily("match_ms.", "match_ms.<i>", "search time when match i was accepted")) {}

const P04TimingRows& TimingRows() {
  static const P04TimingRows kRows;
  return kRows;
}

namespace {

using reports::Direction;
using reports::ResultRow;

std::string Num(double v, int decimals = 3) { return std::isnan(v) ? "-" : reports::FormatFixedC(v, decimals); }
std::string Rate(double f) { return reports::FormatGeneralC(f); }
std::string Size(int k) { return "objects=" + std::to_string(k); }

kit::RowRefs WhereSize(const kit::RowRefs& rows, int k) {
  return kit::Where(rows, TimingRows().library_objects, double(k));
}

// ---------------------------------------------------------------- first_detection (Fig. 10)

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
                std::to_string(lo.k) + " -> " + std::to_string(hi.k) + " objects) costs at most " + Num(bound, 1) +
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
  c.evidence = "mean " + what + " " + Num(b->mean, 2) + " (" + std::to_string(hi.k) +
               " objects, n = " + std::to_string(b->n) + ") / " + Num(a->mean, 2) + " (" + std::to_string(lo.k) +
               ", n = " + std::to_string(a->n) + ") = " + Num(r->ratio, 2) + "x, 95 % [" + Num(r->low, 2) + ", " +
               Num(r->high, 2) + "] (delta method on the log ratio)";
  return c;
}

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
      table.rows.push_back({target, std::to_string(k), Num(s.entries, 0), Num(s.mb, 3), std::to_string(s.runs),
                            std::to_string(s.found), Num(s.ms ? s.ms->mean : NAN, 2), Num(s.ms ? s.ms->sd : NAN, 2),
                            Num(s.pairs ? s.pairs->mean : NAN, 1), Num(s.pairs ? s.pairs->sd : NAN, 1),
                            Num(s.edgelets_ms, 2), Num(s.whole_ms ? s.whole_ms->mean : NAN, 2),
                            Num(s.whole_pairs ? s.whole_pairs->mean : NAN, 1)});
      const std::string suffix = "/" + target + "/" + Size(k);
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
    sink.Add("library_mb/" + Size(k), sum / values.size(), Direction::kLowerIsBetter);
    mb.x.push_back(k), mb.y.push_back(sum / values.size());
  }
  size_chart.series.push_back(std::move(mb));
  report->tables.push_back(std::move(table));
  report->line_charts.push_back(std::move(time_chart));
  report->line_charts.push_back(std::move(pairs_chart));
  report->line_charts.push_back(std::move(size_chart));
  return Status::Ok();
}

// ---------------------------------------------------------------- budget (Figs. 6, 8)

/// One library size at one frame rate: the matches accepted within the budget, over all searches.
struct BudgetCell {
  int searches = 0, targets = 0, hits = 0, detections = 0, false_detections = 0;
  std::map<std::string, std::pair<int, int>> found_runs;  // object -> (searches it was scored in, found in)
};

/// What one search found within `budget_ms` (the line detector's time included): per truth box a correct detection,
/// the detections and false ones, the time of the first correct detection (ms since the frame began).
struct WithinBudget {
  std::vector<TruthRecord> truth;
  std::vector<bool> hit;
  int detections = 0, false_detections = 0;
  std::optional<double> first_correct_ms;
};

Result<WithinBudget> SearchWithin(const ResultRow& r, double budget_ms) {
  const P04TimingRows& f = TimingRows();
  WithinBudget out;
  PB_ASSIGN_OR_RETURN(out.truth, DecodeTruth(f.truth.Get(r)));
  PB_ASSIGN_OR_RETURN(std::vector<ScoredMatch> matches, DecodeMatches(f.matches.Get(r)));
  const double edgelets_ms = f.edgelets_ms.Get(r).value_or(0);
  out.hit.assign(out.truth.size(), false);
  for (size_t i = 0; i < matches.size(); ++i) {
    const std::optional<double> ms = f.match_ms.At(MatchTimeKey(i)).Get(r);
    if (!ms) return InvalidInput("row " + r.trial_id + ": no " + MatchTimeKey(i));
    if (edgelets_ms + *ms > budget_ms) break;  // accepted in order: the rest came later
    const ScoredMatch& m = matches[i];
    ++out.detections;
    if (m.truth < 0 || m.truth >= int(out.truth.size())) {
      ++out.false_detections;
      continue;
    }
    const bool ignored = out.truth[size_t(m.truth)].ignored;
    if (out.hit[size_t(m.truth)] && !ignored) ++out.false_detections;  // a second box on one target
    if (!ignored && !out.first_correct_ms) out.first_correct_ms = edgelets_ms + *ms;
    out.hit[size_t(m.truth)] = true;
  }
  return out;
}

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

/// Whether the search of `r` found its focus object within the budget, and when.
Result<std::pair<bool, std::optional<double>>> FocusFound(const ResultRow& r, double budget_ms) {
  PB_ASSIGN_OR_RETURN(const WithinBudget w, SearchWithin(r, budget_ms));
  const std::string& focus = TimingRows().focus.Get(r);
  bool found = false;
  for (size_t t = 0; t < w.truth.size(); ++t) found |= w.hit[t] && !w.truth[t].ignored && w.truth[t].label == focus;
  return std::make_pair(found, w.first_correct_ms);
}

/// Fig. 9: per clip object the gaps (in frames) between consecutive frames with a correct detection of it, and the
/// share of gaps of at most gap_within_frames ("found within 3 processed-frames from a previous correct detection").
Status AddGaps(const kit::RowRefs& ok, const P04TimingParams& p, kit::MetricSink* sink,
               reports::ExperimentReport* report) {
  const P04TimingRows& f = TimingRows();
  const std::vector<int> edges = {1, 2, 3, 4, 6, 11};  // bins [1], [2], [3], [4, 5], [6, 10], [11, ...)
  reports::Table t{"fig9_gaps",
                   "Fig. 9: frames between consecutive correct detections of the clip's object",
                   {"library_objects", "frame_rate", "object", "frames", "frames_found", "gaps",
                    "within_" + std::to_string(p.gap_within_frames), "gap_1", "gap_2", "gap_3", "gap_4_5", "gap_6_10",
                    "gap_over_10"},
                   {}};
  for (int k : p.library_sizes) {
    const kit::RowRefs rows = WhereSize(ok, k);
    for (double rate : p.frame_rates) {
      double share_sum = 0;
      int share_n = 0;
      for (const std::string& object : p.clip_targets) {
        std::map<int, std::vector<int>> found_frames;  // seed -> frames, ascending
        int frames = 0;
        for (const ResultRow* r : kit::Where(rows, f.focus, object)) {
          PB_ASSIGN_OR_RETURN(const auto found, FocusFound(*r, 1000.0 / rate));
          ++frames;
          if (found.first) found_frames[int(f.seed.Get(*r).value_or(0))].push_back(int(f.frame.Get(*r).value_or(0)));
        }
        std::vector<int> hist(edges.size(), 0);
        int gaps = 0, within = 0, found = 0;
        for (auto& [seed, list] : found_frames) {
          std::sort(list.begin(), list.end());
          found += int(list.size());
          for (size_t i = 1; i < list.size(); ++i) {
            const int gap = list[i] - list[i - 1];
            ++gaps;
            within += gap <= p.gap_within_frames ? 1 : 0;
            size_t b = 0;
            while (b + 1 < edges.size() && gap >= edges[b + 1]) ++b;
            ++hist[b];
          }
        }
        std::vector<std::string> row = {std::to_string(k), Rate(rate), object, std::to_string(frames),
                                        std::to_string(found), std::to_string(gaps),
                                        gaps ? Num(double(within) / gaps) : "-"};
        for (int h : hist) row.push_back(std::to_string(h));
        t.rows.push_back(std::move(row));
        // Always reported (NaN without a gap), so the paper's rows always find them.
        sink->AddTiming("gap_within/" + object + "/" + Size(k) + "/fps=" + Rate(rate),
                        gaps ? double(within) / gaps : NAN, Direction::kHigherIsBetter);
        if (gaps > 0) share_sum += double(within) / gaps, ++share_n;
      }
      sink->AddTiming("gap_within_mean/" + Size(k) + "/fps=" + Rate(rate), share_n ? share_sum / share_n : NAN,
                      Direction::kHigherIsBetter);
    }
  }
  report->tables.push_back(std::move(t));
  return Status::Ok();
}

/// Fig. 11: per clip object and clutter-share bin (0.1 wide) the frames, the share with a correct detection of the
/// object within the budget and the mean time to it; the claim on the frames of [clutter_claim_low, high).
Status AddClutter(const kit::RowRefs& ok, const P04TimingParams& p, kit::MetricSink* sink,
                  reports::ExperimentReport* report) {
  const P04TimingRows& f = TimingRows();
  reports::Table t{"fig11_clutter",
                   "Fig. 11: success and time to the first correct detection against the clutter share",
                   {"library_objects", "frame_rate", "object", "clutter_share", "frames", "found", "found_share",
                    "first_correct_ms_mean"},
                   {}};
  for (int k : p.library_sizes) {
    const kit::RowRefs rows = WhereSize(ok, k);
    for (double rate : p.frame_rates) {
      int claim_n = 0, claim_found = 0;
      for (const std::string& object : p.clip_targets) {
        std::vector<int> n(10, 0), found(10, 0);
        std::vector<double> ms(10, 0.0);
        for (const ResultRow* r : kit::Where(rows, f.focus, object)) {
          const double share = f.clutter_share.Get(*r).value_or(NAN);
          if (std::isnan(share)) continue;
          PB_ASSIGN_OR_RETURN(const auto outcome, FocusFound(*r, 1000.0 / rate));
          const size_t b = size_t(std::clamp(int(share * 10), 0, 9));
          ++n[b];
          if (outcome.first) ++found[b], ms[b] += outcome.second.value_or(0);
          if (share >= p.clutter_claim_low && share < p.clutter_claim_high) {
            ++claim_n;
            claim_found += outcome.first ? 1 : 0;
          }
        }
        for (size_t b = 0; b < n.size(); ++b) {
          if (n[b] == 0) continue;
          t.rows.push_back({std::to_string(k), Rate(rate), object, Num(b / 10.0, 1) + "-" + Num((b + 1) / 10.0, 1),
                            std::to_string(n[b]), std::to_string(found[b]), Num(double(found[b]) / n[b]),
                            found[b] ? Num(ms[b] / found[b], 1) : "-"});
        }
      }
      reports::Claim c;
      c.id = "clutter_up_to_" + Num(p.clutter_claim_high * 100, 0) + "pct_" + Size(k).substr(8) + "_objects_" + Rate(rate) + "fps";
      c.statement = "Sec. IV-D, Fig. 11: 'the approach can tolerate clutter increased up to 70 % of the edge pixels' at 5 fps: "
                    "the object found in at least half of the frames whose clutter share is " +
                    Num(p.clutter_claim_low, 2) + "-" + Num(p.clutter_claim_high, 2) + " (our reading of 'tolerate')";
      c.unit = "share of frames";
      if (claim_n == 0) {
        c.evidence = "no frame with that clutter share";
        sink->AddTiming("found_share_at_clutter/" + Size(k) + "/fps=" + Rate(rate), NAN, Direction::kHigherIsBetter);
      } else {
        const evaluators::Interval ci = evaluators::WilsonInterval(claim_found, claim_n);
        c.verdict = kit::VerdictFromInterval(ci.low - 0.5, ci.high - 0.5, /*above=*/true);
        c.deciding_value = double(claim_found) / claim_n, c.interval_low = ci.low, c.interval_high = ci.high;
        c.evidence = std::to_string(claim_found) + " of " + std::to_string(claim_n) + " frames (Wilson 95 %)";
        sink->AddTiming("found_share_at_clutter/" + Size(k) + "/fps=" + Rate(rate), *c.deciding_value,
                        Direction::kHigherIsBetter);
      }
      report->claims.push_back(std::move(c));
    }
  }
  report->tables.push_back(std::move(t));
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
  return Num(double(successes) / n) + " [" + Num(ci.low) + ", " + Num(ci.high) + "]";
}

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
    if (pairs) sink.Add("pairs_tried_mean/" + Size(k), pairs->mean, Direction::kLowerIsBetter);
    reports::LineSeries rs{Size(k), {}, {}}, ps{Size(k), {}, {}};
    std::vector<double> recalls;
    for (double rate : p.frame_rates) {
      const double budget = 1000.0 / rate;
      BudgetCell cell;
      for (const ResultRow* r : rows) PB_RETURN_IF_ERROR(AddSearch(*r, budget, &cell));
      const double recall = cell.targets ? double(cell.hits) / cell.targets : NAN;
      const int correct = cell.detections - cell.false_detections;
      const double precision = cell.detections ? double(correct) / cell.detections : NAN;
      recalls.push_back(recall);
      table.rows.push_back({std::to_string(k), Rate(rate), Num(budget, 1), std::to_string(cell.searches),
                            std::to_string(cell.targets), std::to_string(cell.hits),
                            WithInterval(cell.hits, cell.targets), std::to_string(cell.detections),
                            WithInterval(correct, cell.detections), Num(pairs ? pairs->mean : NAN, 0),
                            Num(spent ? spent->mean : NAN, 2)});
      const std::string suffix = "/" + Size(k) + "/fps=" + Rate(rate);
      if (!std::isnan(recall)) sink.AddTiming("recall" + suffix, recall, Direction::kHigherIsBetter);
      if (!std::isnan(precision)) sink.AddTiming("precision" + suffix, precision, Direction::kHigherIsBetter);
      if (!std::isnan(recall)) rs.x.push_back(rate), rs.y.push_back(recall);
      if (!std::isnan(precision)) ps.x.push_back(rate), ps.y.push_back(precision);
      for (const auto& [object, runs] : cell.found_runs) {
        objects.rows.push_back(
            {std::to_string(k), Rate(rate), object, std::to_string(runs.first), std::to_string(runs.second)});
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
        claim.id = "recall_at_least_" + Num(p.recall_level * 100, 0) + "pct_at_" + Rate(rate) + "fps_" +
                   Size(k).substr(8) + "_objects";
        claim.statement = "Sec. IV-B, Fig. 8: above " + Num(p.recall_level * 100, 0) + " % recall at about " +
                          Rate(rate) + " fps (" + Num(budget, 0) + " ms a frame) searching for " + std::to_string(k) +
                          " object(s)";
        claim.unit = "recall";
        const evaluators::Interval ci = evaluators::WilsonInterval(cell.hits, cell.targets);
        claim.verdict = kit::VerdictFromInterval(ci.low - p.recall_level, ci.high - p.recall_level, /*above=*/true);
        claim.deciding_value = recall, claim.interval_low = ci.low, claim.interval_high = ci.high;
        claim.evidence = std::to_string(cell.hits) + " of " + std::to_string(cell.targets) + " targets found within " +
                         Num(budget, 1) + " ms (Wilson 95 %); the paper's laptop, ours this machine";
        report->claims.push_back(std::move(claim));
      }
    }
    recall_chart.series.push_back(std::move(rs));
    precision_chart.series.push_back(std::move(ps));
    // Always reported (NaN when recall never reaches the level), so the paper's rows always find them.
    const std::optional<double> at = FrameRateAtRecall(p.frame_rates, recalls, p.recall_level);
    rate_at_level[k] = at.value_or(NAN);
    sink.AddTiming("fps_at_recall/" + Size(k), at.value_or(NAN), Direction::kHigherIsBetter);
    sink.AddTiming("ms_at_recall/" + Size(k), at ? 1000.0 / *at : NAN, Direction::kLowerIsBetter);
  }
  if (!p.clip_targets.empty()) {
    PB_RETURN_IF_ERROR(AddGaps(ok, p, &sink, report));
    PB_RETURN_IF_ERROR(AddClutter(ok, p, &sink, report));
  }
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

}  // namespace

Status AggregateP04Timing(const std::vector<ResultRow>& rows, const P04TimingParams& p,
                          reports::ExperimentReport* report) {
  const kit::RowIndex index(rows);
  const kit::RowRefs ok = index.AllOk(p.method.label);
  if (p.mode == TimingMode::kFirstDetection) return AggregateFirstDetection(ok, p, report);
  return AggregateBudget(ok, p, report);
}

}  // namespace perceptbench::experiments::p04
