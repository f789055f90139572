// The report of the "p01_tabletop_recognition" family: per method the recognition rate with its
// Wilson interval and the headline metrics, the recognition / hidden-affordance / per-object tables,
// time per stage, the occlusion sweep (rate vs visible fraction of the target) and the paper's
// Table I layout (ours / paper / difference per scene).
//
// Denominator: the objects in view of the camera (every object of an accepted draw). An object out
// of view (only when no draw within max_view_redraws had all in view) is counted apart; an in-view
// object with too few points above the plane to form a cluster is counted in the denominator (a
// recognition failure) and also reported as not segmentable. Failed rows (scene composition or
// rendering failed) have no object count; they are reported as a count and excluded from the rates.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p01 {
namespace {

using reports::Direction;
using reports::FormatFixedC;
using reports::ResultRow;

using Count = std::pair<int, int>;  // (successes, n)

/// Whether the 0/1 field `f` of `r` is set; `absent` where the row does not hold it.
bool Yes(const ResultRow& r, const kit::ValueField& f, bool absent = false) {
  const auto v = f.Get(r);
  return v ? *v > 0.5 : absent;
}

void AddTo(Count* c, bool success) {
  c->first += success;
  c->second += 1;
}

std::string Ratio(const Count& c) { return std::to_string(c.first) + "/" + std::to_string(c.second); }

/// Everything the report needs of one method's ok rows.
struct MethodTally {
  int n = 0, correct = 0, visual = 0, topn = 0, model_ok = 0, segmented = 0, failed = 0;
  double icp_runs = 0, icp_converged = 0, icp_iterations = 0;  // over every recognition's ICP runs
  int not_in_view = 0, not_segmentable = 0;
  std::vector<double> rot, trans, rec_ms;
  std::map<std::string, std::vector<double>> stage_ms;  // stage -> ms per recognised object
  int aff_n = 0, pose_right = 0, all_right = 0;
  std::map<std::string, Count> aff_right;  // affordance -> (right, n)
  std::map<std::string, Count> cat_rate;   // category -> (correct, n)
  std::map<int, Count> bin_rate;           // sweep bin -> (correct targets, targets)
  std::map<std::string, Count> per_scene;  // scene -> (correct, objects in view)
  std::map<std::string, int> not_segmentable_per_scene;

  double Rate(int k) const { return n > 0 ? static_cast<double>(k) / n : 0.0; }
  /// A table cell: the rate to 4 decimals, "n/a" without a scored object.
  std::string RateText(int k) const { return n > 0 ? FormatFixedC(Rate(k), 4) : "n/a"; }
};

void TallyAffordances(const ResultRow& r, const std::vector<std::string>& vocab, MethodTally* t) {
  const TabletopRows& f = Rows();
  if (!f.stable_pose_correct.Get(r)) return;
  ++t->aff_n;
  t->pose_right += Yes(r, f.stable_pose_correct);
  t->all_right += Yes(r, f.affordances_correct);
  for (const auto& a : vocab) {
    const auto v = f.AffCorrect(a).Get(r);
    if (v) AddTo(&t->aff_right[a], *v > 0.5);
  }
}

MethodTally Tally(const kit::RowRefs& ok_rows, int failed, const std::vector<std::string>& vocab) {
  const TabletopRows& f = Rows();
  MethodTally t;
  t.failed = failed;
  for (const ResultRow* r : ok_rows) {
    if (!Yes(*r, f.in_view, true)) {
      ++t.not_in_view;
      continue;
    }
    ++t.n;
    const bool ok = Yes(*r, f.correct);
    const bool segmentable = Yes(*r, f.segmentable, true);
    t.not_segmentable += !segmentable;
    if (!segmentable && f.scene.Has(*r)) ++t.not_segmentable_per_scene[f.scene.Get(*r)];
    t.correct += ok;
    t.topn += Yes(*r, f.topn_correct);
    t.visual += Yes(*r, f.visual_correct);
    t.icp_runs += f.icp_runs.Get(*r).value_or(0.0);
    t.icp_converged += f.icp_runs_converged.Get(*r).value_or(0.0);
    t.icp_iterations += f.icp_runs_iterations.Get(*r).value_or(0.0);
    t.model_ok += Yes(*r, f.model_correct);
    t.segmented += Yes(*r, f.segmented);
    if (ok) {
      t.rot.push_back(f.rot_err_deg.Get(*r).value_or(0.0));
      t.trans.push_back(f.trans_err_mm.Get(*r).value_or(0.0));
    }
    if (const auto ms = f.recognize.Get(*r)) t.rec_ms.push_back(*ms);
    for (const auto& [stage, ms] : kit::Entries(*r, f.stage)) t.stage_ms[stage].push_back(ms);
    if (f.scene.Has(*r)) AddTo(&t.per_scene[f.scene.Get(*r)], ok);
    if (f.category.Has(*r)) AddTo(&t.cat_rate[f.category.Get(*r)], ok);
    if (const auto bin = f.bin.Get(*r); bin && f.role.Has(*r) && f.role.Get(*r) == "target") {
      AddTo(&t.bin_rate[static_cast<int>(*bin)], ok);
    }
    TallyAffordances(*r, vocab, &t);
  }
  return t;
}

// Every metric AddMethodMetrics can report for a method label L, "<name>/<L>" (the conditional ones
// too: rotation errors need a recognised object, affordances a scored stable pose).
constexpr const char* kMethodMetrics[] = {
    "recognition_rate", "recognition_pct",   "recognition_ci95_low", "recognition_ci95_high", "correct_count",
    "objects",          "topn_rate",         "segmented_rate",       "failed_rows",           "not_in_view",
    "not_segmentable",  "not_segmented",     "median_rot_err_deg",   "median_trans_err_mm",   "recognize_ms",
    "stable_pose_accuracy", "affordance_accuracy", "affordance_pct", "model_rate", "visual_rate", "visual_pct",
    "visual_count", "visual_ci95_low", "visual_ci95_high", "topn_count", "icp_runs", "icp_converged_fraction",
    "icp_mean_iterations"};

// Rates, shares and their intervals exist only over at least one scored object (n > 0): a method whose
// rows were all skipped or failed reports its counts (0 objects) and no rate.
void AddMethodMetrics(const std::string& L, const MethodTally& t, kit::MetricSink* sink) {
  const bool rated = t.n > 0;
  const double rate = t.Rate(t.correct);
  const auto ci = evaluators::WilsonInterval(t.correct, t.n);
  if (rated) {
    sink->Add("recognition_rate/" + L, rate, Direction::kHigherIsBetter);
    sink->Add("recognition_pct/" + L, 100.0 * rate, Direction::kHigherIsBetter);  // the paper's unit
    sink->Add("recognition_ci95_low/" + L, ci.low, Direction::kHigherIsBetter);
    sink->Add("recognition_ci95_high/" + L, ci.high, Direction::kHigherIsBetter);
  }
  sink->Add("correct_count/" + L, t.correct, Direction::kHigherIsBetter);
  sink->Add("objects/" + L, t.n, Direction::kHigherIsBetter);
  if (rated) {
    sink->Add("topn_rate/" + L, t.Rate(t.topn), Direction::kHigherIsBetter);
    sink->Add("segmented_rate/" + L, t.Rate(t.segmented), Direction::kHigherIsBetter);
  }
  sink->Add("failed_rows/" + L, t.failed, Direction::kLowerIsBetter);
  sink->Add("not_in_view/" + L, t.not_in_view, Direction::kLowerIsBetter);
  sink->Add("not_segmentable/" + L, t.not_segmentable, Direction::kLowerIsBetter);
  sink->Add("not_segmented/" + L, t.n - t.segmented, Direction::kLowerIsBetter);
  if (!t.rot.empty()) {
    sink->Add("median_rot_err_deg/" + L, evaluators::Median(t.rot), Direction::kLowerIsBetter);
    sink->Add("median_trans_err_mm/" + L, evaluators::Median(t.trans), Direction::kLowerIsBetter);
  }
  sink->AddMedianTiming("recognize_ms/" + L, t.rec_ms);
  // The scores beside the strict one (TabletopParams): model right, visual, top-N.
  const auto visual_ci = evaluators::WilsonInterval(t.visual, t.n);
  if (rated) {
    sink->Add("model_rate/" + L, t.Rate(t.model_ok), Direction::kHigherIsBetter);
    sink->Add("visual_rate/" + L, t.Rate(t.visual), Direction::kHigherIsBetter);
    sink->Add("visual_pct/" + L, 100.0 * t.Rate(t.visual), Direction::kHigherIsBetter);
  }
  sink->Add("visual_count/" + L, t.visual, Direction::kHigherIsBetter);
  if (rated) {
    sink->Add("visual_ci95_low/" + L, visual_ci.low, Direction::kHigherIsBetter);
    sink->Add("visual_ci95_high/" + L, visual_ci.high, Direction::kHigherIsBetter);
  }
  sink->Add("topn_count/" + L, t.topn, Direction::kHigherIsBetter);
  if (t.icp_runs > 0) {
    sink->Add("icp_runs/" + L, t.icp_runs, Direction::kLowerIsBetter);
    sink->Add("icp_converged_fraction/" + L, t.icp_converged / t.icp_runs, Direction::kHigherIsBetter);
    sink->Add("icp_mean_iterations/" + L, t.icp_iterations / t.icp_runs, Direction::kLowerIsBetter);
  }
  if (t.aff_n > 0) {
    sink->Add("stable_pose_accuracy/" + L, static_cast<double>(t.pose_right) / t.aff_n, Direction::kHigherIsBetter);
    sink->Add("affordance_accuracy/" + L, static_cast<double>(t.all_right) / t.aff_n, Direction::kHigherIsBetter);
    sink->Add("affordance_pct/" + L, 100.0 * t.all_right / t.aff_n, Direction::kHigherIsBetter);
  }
}

std::vector<std::string> SummaryLine(const std::string& L, const MethodTally& t) {
  const auto ci = evaluators::WilsonInterval(t.correct, t.n);
  auto median = [](const std::vector<double>& v, int digits) {
    return v.empty() ? std::string() : FormatFixedC(evaluators::Median(v), digits);
  };
  return {L,
          std::to_string(t.correct),
          std::to_string(t.n),
          t.RateText(t.correct),
          t.n > 0 ? FormatFixedC(ci.low, 4) : "n/a",
          t.n > 0 ? FormatFixedC(ci.high, 4) : "n/a",
          t.RateText(t.topn),
          t.RateText(t.model_ok),
          t.RateText(t.segmented),
          std::to_string(t.not_segmentable),
          std::to_string(t.n - t.segmented),
          std::to_string(t.not_in_view),
          median(t.rot, 2),
          median(t.trans, 2),
          median(t.rec_ms, 1)};
}

/// "k/n" and the rate of one score.
void AddScore(int k, const MethodTally& t, std::vector<std::string>* line) {
  line->push_back(std::to_string(k) + "/" + std::to_string(t.n));
  line->push_back(t.RateText(k));
}

std::vector<std::string> ScoresLine(const std::string& L, const MethodTally& t) {
  std::vector<std::string> line = {L};
  AddScore(t.model_ok, t, &line);
  AddScore(t.visual, t, &line);
  AddScore(t.correct, t, &line);
  AddScore(t.topn, t, &line);
  line.push_back(t.icp_runs > 0 ? FormatFixedC(t.icp_converged / t.icp_runs, 4) : "");
  line.push_back(t.icp_runs > 0 ? FormatFixedC(t.icp_iterations / t.icp_runs, 1) : "");
  return line;
}

std::vector<std::string> AffordanceLine(const std::string& L, const MethodTally& t,
                                        const std::vector<std::string>& vocab) {
  std::vector<std::string> line = {L, std::to_string(t.aff_n), FormatFixedC(double(t.pose_right) / t.aff_n, 4),
                                   FormatFixedC(double(t.all_right) / t.aff_n, 4)};
  for (const auto& a : vocab) {
    auto it = t.aff_right.find(a);
    line.push_back(it == t.aff_right.end() || it->second.second == 0
                       ? ""
                       : FormatFixedC(double(it->second.first) / it->second.second, 4) + " (" +
                             std::to_string(it->second.second) + ")");
  }
  return line;
}

reports::BarChartFigure StageBars(const std::string& L, const MethodTally& t) {
  reports::BarChartFigure bars;
  bars.id = "stage_ms_" + L;
  bars.title = "Time per segmented object, " + L + " (median, p90 whisker)";
  bars.value_label = "ms";
  for (const auto& [stage, v] : t.stage_ms) {
    bars.labels.push_back(stage);
    bars.values.push_back(evaluators::Median(v));
    bars.upper.push_back(evaluators::P90(v));
  }
  return bars;
}

double BinMiddle(const TabletopParams& p, size_t b) { return 0.5 * (p.visible_bins[b].first + p.visible_bins[b].second); }

// "target_rate_visib_<bin middle, 2 decimals>/<L>": the target's recognition rate in one visibility bin.
std::string VisibilityMetricName(double x, const std::string& L) {
  char name[64];
  std::snprintf(name, sizeof(name), "target_rate_visib_%.2f/", x);
  return name + L;
}

/// The target's recognition rate per visibility bin, with a metric per bin.
reports::LineSeries SweepSeries(const std::string& L, const MethodTally& t, const TabletopParams& p,
                                kit::MetricSink* sink) {
  reports::LineSeries series;
  series.name = L;
  for (size_t b = 0; b < p.visible_bins.size(); ++b) {
    auto it = t.bin_rate.find(static_cast<int>(b));
    if (it == t.bin_rate.end() || it->second.second == 0) continue;
    const double x = BinMiddle(p, b);
    const double y = double(it->second.first) / it->second.second;
    series.x.push_back(x);
    series.y.push_back(y);
    sink->Add(VisibilityMetricName(x, L), y, Direction::kHigherIsBetter);
  }
  return series;
}

reports::Table SweepTable(const reports::LineChartFigure& sweep, const TabletopParams& p) {
  reports::Table table{"occlusion_sweep", "Target recognition rate per visible-fraction bin", {"bin"}, {}};
  for (const auto& m : p.methods) table.columns.push_back(m.label);
  for (size_t b = 0; b < p.visible_bins.size(); ++b) {
    std::vector<std::string> line = {FormatFixedC(p.visible_bins[b].first, 2) + "-" +
                                     FormatFixedC(p.visible_bins[b].second, 2)};
    const double x = BinMiddle(p, b);
    for (const auto& s : sweep.series) {
      std::string cell;
      for (size_t i = 0; i < s.x.size(); ++i) {
        if (std::abs(s.x[i] - x) < 1e-9) cell = FormatFixedC(s.y[i], 4);
      }
      line.push_back(cell);
    }
    table.rows.push_back(std::move(line));
  }
  return table;
}

/// Per-object columns: the model set's categories, else those the rows hold (first seen first).
std::vector<std::string> Categories(const std::vector<ResultRow>& rows, const TabletopReportInput& in) {
  std::vector<std::string> cats = in.categories;
  if (!cats.empty()) return cats;
  for (const auto& r : rows) {
    if (!Rows().category.Has(r)) continue;
    const std::string& c = Rows().category.Get(r);
    if (std::find(cats.begin(), cats.end(), c) == cats.end()) cats.push_back(c);
  }
  return cats;
}

/// The paper's Table I layout. "ours" = correct / objects in view of that method's rows (all the
/// scene's objects once every object is in view); "paper" = the paper's count over its objects; the
/// last two columns count the in-view objects and, of those, the ones with too few points above the
/// plane to be segmented (they stay in the denominator as failures).
reports::Table PaperTable1(const TabletopReportInput& in, const std::map<std::string, MethodTally>& tallies) {
  const TabletopParams& p = *in.params;
  const std::vector<TrialPlan>& trials = *in.trials;
  reports::Table t{"table1", p.paper_table_title.empty() ? "Table I" : p.paper_table_title, {"scene"}, {}};
  for (const auto& col : p.paper_columns) {
    for (const char* what : {" ours", " paper", " diff"}) t.columns.push_back(col.header + what);
  }
  t.columns.push_back("objects in view");
  t.columns.push_back("not segmentable");
  const size_t nc = p.paper_columns.size();
  std::vector<int> ours_total(nc, 0), paper_total(nc, 0), ours_n_total(nc, 0);
  int objects_total = 0, in_view_total = 0, not_segmentable_total = 0;
  const MethodTally& first = tallies.at(p.methods.front().label);
  for (size_t s = 0; s < trials.size(); ++s) {
    const int n = trials[s].num_objects;
    objects_total += n;
    std::vector<std::string> line = {"Scene " + std::to_string(s + 1)};
    int in_view = 0;
    for (size_t c = 0; c < nc; ++c) {
      const PaperColumn& col = p.paper_columns[c];
      const auto& by_scene = tallies.at(col.method).per_scene;
      const auto it = by_scene.find(trials[s].id);
      const Count ours = it == by_scene.end() ? Count{0, 0} : it->second;
      if (c == 0) in_view = ours.second;
      const int paper = s < col.per_scene.size() ? col.per_scene[s] : -1;
      ours_total[c] += ours.first;
      ours_n_total[c] += ours.second;
      paper_total[c] += std::max(0, paper);
      line.push_back(Ratio(ours));
      line.push_back(paper >= 0 ? std::to_string(paper) + "/" + std::to_string(n) : "");
      line.push_back(paper >= 0 ? std::to_string(ours.first - paper) : "");
    }
    const auto ns = first.not_segmentable_per_scene.find(trials[s].id);
    const int not_seg = ns == first.not_segmentable_per_scene.end() ? 0 : ns->second;
    in_view_total += in_view;
    not_segmentable_total += not_seg;
    line.push_back(std::to_string(in_view) + "/" + std::to_string(n));
    line.push_back(std::to_string(not_seg));
    t.rows.push_back(std::move(line));
  }
  std::vector<std::string> total = {"Total"}, pct = {"Percentage"};
  for (size_t c = 0; c < nc; ++c) {
    total.push_back(std::to_string(ours_total[c]) + "/" + std::to_string(ours_n_total[c]));
    total.push_back(std::to_string(paper_total[c]) + "/" + std::to_string(objects_total));
    total.push_back(std::to_string(ours_total[c] - paper_total[c]));
    const double po = 100.0 * ours_total[c] / std::max(1, ours_n_total[c]);
    const double pp = 100.0 * paper_total[c] / std::max(1, objects_total);
    pct.push_back(FormatFixedC(po, 1) + " %");
    pct.push_back(FormatFixedC(pp, 1) + " %");
    pct.push_back(FormatFixedC(po - pp, 1));
  }
  total.push_back(std::to_string(in_view_total) + "/" + std::to_string(objects_total));
  total.push_back(std::to_string(not_segmentable_total));
  pct.push_back(FormatFixedC(100.0 * in_view_total / std::max(1, objects_total), 1) + " %");
  pct.push_back(FormatFixedC(100.0 * not_segmentable_total / std::max(1, in_view_total), 1) + " %");
  t.rows.push_back(std::move(total));
  t.rows.push_back(std::move(pct));
  return t;
}

/// The tables filled per method, in the report's order.
struct MethodTables {
  reports::Table summary, scores, afford, per_category;
  reports::LineChartFigure sweep;
};

MethodTables EmptyTables(const TabletopParams& p, const std::vector<std::string>& vocab,
                         const std::vector<std::string>& cats) {
  MethodTables t;
  t.summary = {"recognition",
               "Recognition with a correct pose (right model, MSSD <= " + FormatFixedC(p.correct_mssd_fraction, 2) +
                   " x diameter, " + p.scoring_symmetries + " symmetries)",
               {"method", "correct", "objects", "rate", "wilson95_low", "wilson95_high", "topn_rate", "model_rate",
                "segmented_rate", "not_segmentable", "not_segmented", "not_in_view", "median_rot_err_deg",
                "median_trans_err_mm", "median_recognize_ms"},
               {}};
  t.scores = {"scores",
              "Scores per method, poses under the " + p.scoring_symmetries +
                  " symmetries: model right; visual (model right, e_VSD < " + FormatFixedC(p.vsd_threshold, 2) +
                  " at tau " + FormatFixedC(1000.0 * p.vsd_tau_m, 0) + " mm, delta " +
                  FormatFixedC(1000.0 * p.vsd_delta_m, 0) + " mm, and MSSD <= " +
                  FormatFixedC(p.visual_mssd_fraction, 2) + " x diameter); strict (MSSD <= " +
                  FormatFixedC(p.correct_mssd_fraction, 2) +
                  " x diameter); top-N (a strict-correct pose among the N hypotheses); ICP runs converged and "
                  "their mean iterations",
              {"method", "model_right", "model_rate", "visual", "visual_rate", "strict", "strict_rate", "topn",
               "topn_rate", "icp_converged_fraction", "icp_mean_iterations"},
              {}};
  t.afford = {"hidden_affordances",
              "Hidden 0-order affordances of correctly recognised objects (fraction right)",
              {"method", "correct_recognitions", "stable_pose_right", "all_affordances_right"},
              {}};
  for (const auto& a : vocab) t.afford.columns.push_back(a);
  t.per_category = {"per_category", "Recognition rate per object", {"method"}, {}};
  for (const auto& c : cats) t.per_category.columns.push_back(c);
  t.sweep.id = "occlusion_sweep";
  t.sweep.title = "Recognition rate of the occluded target vs its visible fraction";
  t.sweep.x_label = "visible fraction of the target";
  t.sweep.y_label = "recognition rate (correct pose)";
  return t;
}

}  // namespace

std::vector<std::string> TabletopMetricNames(const TabletopParams& p) {
  std::vector<std::string> names;
  for (const auto& method : p.methods) {
    for (const char* metric : kMethodMetrics) names.push_back(std::string(metric) + "/" + method.label);
    for (size_t b = 0; b < p.visible_bins.size(); ++b) names.push_back(VisibilityMetricName(BinMiddle(p, b), method.label));
  }
  return names;
}

Status AggregateTabletopRows(const std::vector<ResultRow>& rows, const TabletopReportInput& in,
                             reports::ExperimentReport* report) {
  const TabletopParams& p = *in.params;
  std::vector<std::string> vocab = aff::PaperAffordances();
  std::sort(vocab.begin(), vocab.end());
  const std::vector<std::string> cats = Categories(rows, in);
  MethodTables tables = EmptyTables(p, vocab, cats);
  const kit::RowIndex index(rows);
  kit::MetricSink sink(report);
  std::map<std::string, MethodTally> tallies;
  for (const auto& method : p.methods) {
    const std::string& L = method.label;
    const MethodTally& t = tallies[L] = Tally(index.Ok(L), index.Failed(L), vocab);
    AddMethodMetrics(L, t, &sink);
    tables.summary.rows.push_back(SummaryLine(L, t));
    tables.scores.rows.push_back(ScoresLine(L, t));
    if (t.aff_n > 0) tables.afford.rows.push_back(AffordanceLine(L, t, vocab));
    std::vector<std::string> cat_line = {L};
    for (const auto& c : cats) {
      auto it = t.cat_rate.find(c);
      cat_line.push_back(it == t.cat_rate.end() ? "" : Ratio(it->second));
    }
    tables.per_category.rows.push_back(std::move(cat_line));
    reports::BarChartFigure bars = StageBars(L, t);
    if (!bars.labels.empty()) report->bar_charts.push_back(std::move(bars));
    if (!p.visible_bins.empty()) tables.sweep.series.push_back(SweepSeries(L, t, p, &sink));
  }
  report->tables.push_back(std::move(tables.summary));
  report->tables.push_back(std::move(tables.scores));
  if (!tables.afford.rows.empty()) report->tables.push_back(std::move(tables.afford));
  report->tables.push_back(std::move(tables.per_category));
  if (!p.visible_bins.empty()) {
    report->tables.push_back(SweepTable(tables.sweep, p));
    report->line_charts.push_back(std::move(tables.sweep));
  }
  if (!p.paper_columns.empty() && !p.objects_per_scene.empty()) report->tables.push_back(PaperTable1(in, tallies));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p01
