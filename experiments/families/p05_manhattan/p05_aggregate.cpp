// The report of the "p05_manhattan" family (Fig. 8): per scorer and budget the mean Manhattan error
// over every (frame, seed) sample of every sequence, its roll / pitch / yaw parts and the share within
// share_deg, as a table, a curve per scorer and headline metrics; the budget at which each scorer's
// mean error first drops to 2 degrees (the paper's read-off).
#include <map>
#include <string>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p05_manhattan/p05_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p05fam {

P05Rows::P05Rows()
    : group(schema.Label("group", "the sequence's name (sequences[i].name)")),
      frames(schema.Value("frames", "frames", "processed frames (every frame_step-th pose) with a true frame")),
      failed_frames(schema.Value("failed_frames", "frames", "frames with fewer than min_valid_pixels normals")),
      samples(schema.Value("samples", "samples", "(frame, seed) sample sequences scored")),
      valid_pixels(schema.Value("valid_pixels", "pixels", "mean valid normals per scored frame")),
      no_wall_frames(schema.Value("no_wall_frames", "frames",
                                  "quasi-Manhattan tours: processed frames with no wall in view (no dominant frame; not scored)")),
      error_deg(schema.ValueFamily("error_deg@K", "error_deg@K<budget, 5 digits>", "deg",
                                   "mean Manhattan error (min over the 24 cube symmetries) after K draws")),
      roll_deg(schema.ValueFamily("roll_deg@K", "roll_deg@K<budget>", "deg", "mean |roll| of the residual")),
      pitch_deg(schema.ValueFamily("pitch_deg@K", "pitch_deg@K<budget>", "deg", "mean |pitch| of the residual")),
      yaw_deg(schema.ValueFamily("yaw_deg@K", "yaw_deg@K<budget>", "deg", "mean |yaw| mod 90 of the residual")),
      share(schema.ValueFamily("share_within@K", "share_within@K<budget>", "1",
                               "share of samples whose error is <= share_deg")),
      found(schema.ValueFamily("found@K", "found@K<budget>", "1", "share of samples with a hypothesis")),
      box_frames(schema.Value("box_frames", "frames", "frames given an off-axis box (clutter only)")),
      unplaced_frames(schema.Value("unplaced_frames", "frames", "frames no box of the set share fitted (clutter only; not scored)")),
      box_pixel_share(schema.Value("box_pixel_share", "1", "mean share of the image the box covers in the render (clutter only)")),
      box_normal_share(schema.Value("box_normal_share", "1", "mean share of the scored normals on the box (clutter only)")),
      box_side_m(schema.Value("box_side_m", "m", "mean side of the frames' boxes (clutter only)")),
      locked_box(schema.ValueFamily("locked_box@K", "locked_box@K<budget>", "1",
                                    "share of samples whose estimate is nearer the box's frame than the room's")),
      locked_box_count(schema.ValueFamily("locked_box_count@K", "locked_box_count@K<budget>", "samples",
                                          "samples whose estimate is nearer the box's frame than the room's")),
      normals_ms_per_frame(schema.Timing("normals_ms_per_frame", "integral-image normals per frame")),
      sampling_ms_per_frame(schema.Timing("sampling_ms_per_frame",
                                          "all seeds' sample sequences (largest budget, every scorer) per frame")) {}

const P05Rows& Rows() {
  static const P05Rows kRows;
  return kRows;
}

namespace {

using reports::Direction;
using reports::ResultRow;

// The paper reads each scorer's budget off Fig. 8 where its mean error reaches 2 degrees (Sec. IV).
constexpr double kReadOffDeg = 2.0;

std::string ErrorMetric(int budget, const std::string& scorer) {
  return "mean_error_deg@K" + std::to_string(budget) + "/" + scorer;
}
std::string ShareMetric(int budget, const std::string& scorer) {
  return "share_within@K" + std::to_string(budget) + "/" + scorer;
}
std::string ReadOffMetric(const std::string& scorer) { return "budget_to_2deg/" + scorer; }

/// Per budget: the sample-weighted mean of a keyed field over `rows` (nullopt without samples).
std::vector<std::optional<double>> WeightedMeans(const kit::RowRefs& rows, const kit::KeyedField<kit::ValueField>& field,
                                                 const std::vector<int>& budgets) {
  std::vector<std::optional<double>> out;
  for (int k : budgets) {
    double sum = 0, weight = 0;
    for (const ResultRow* row : rows) {
      const auto v = field.At(field.prefix() + BudgetKey(k)).Get(*row);
      const double n = Rows().samples.Get(*row).value_or(0.0);
      if (!v || n <= 0) continue;
      sum += *v * n;
      weight += n;
    }
    out.push_back(weight > 0 ? std::optional<double>(sum / weight) : std::nullopt);
  }
  return out;
}

std::string Cell(const std::optional<double>& v, int decimals) {
  return v ? reports::FormatFixed(*v, decimals) : std::string("-");
}

struct ScorerCurves {
  std::vector<std::optional<double>> error, roll, pitch, yaw, share;
};

/// `suffix`: "" for every tour, "/manhattan" or "/quasi" for one kind (appended to each metric name
/// and series label).
void AddMetricsAndChart(const std::vector<int>& budgets, const std::vector<std::string>& scorers,
                        const std::vector<ScorerCurves>& curves, const std::string& suffix, kit::MetricSink* sink,
                        reports::LineChartFigure* chart) {
  for (size_t s = 0; s < scorers.size(); ++s) {
    reports::LineSeries series{scorers[s] + suffix, {}, {}};
    std::optional<int> read_off;
    for (size_t b = 0; b < budgets.size(); ++b) {
      if (curves[s].error[b]) {
        sink->Add(ErrorMetric(budgets[b], scorers[s]) + suffix, *curves[s].error[b], Direction::kLowerIsBetter);
        series.x.push_back(budgets[b]);
        series.y.push_back(*curves[s].error[b]);
        if (!read_off && *curves[s].error[b] <= kReadOffDeg) read_off = budgets[b];
      }
      if (curves[s].share[b]) {
        sink->Add(ShareMetric(budgets[b], scorers[s]) + suffix, *curves[s].share[b], Direction::kHigherIsBetter);
      }
    }
    if (read_off) sink->Add(ReadOffMetric(scorers[s]) + suffix, *read_off, Direction::kLowerIsBetter);
    if (!series.x.empty()) chart->series.push_back(std::move(series));
  }
}

/// `kind`: "" for every tour, else "manhattan" or "quasi" (the table's id suffix and title).
reports::Table Fig8Table(const std::vector<int>& budgets, const std::vector<std::string>& scorers,
                         const std::vector<ScorerCurves>& curves, double share_deg, const std::string& kind) {
  reports::Table t;
  t.id = kind.empty() ? "fig8" : "fig8_" + kind;
  t.title = "Fig. 8" + (kind.empty() ? std::string() : ", " + kind + " tours only") +
            ": per budget K, each scorer's mean error, |roll| / |pitch| / |yaw mod 90| (deg) and share <= " +
            reports::FormatNumber(share_deg) + " deg";
  t.columns = {"K"};
  for (const auto& s : scorers) {
    for (const char* c : {"error_deg", "roll_deg", "pitch_deg", "yaw_deg", "share_within"}) t.columns.push_back(s + " " + c);
  }
  for (size_t b = 0; b < budgets.size(); ++b) {
    std::vector<std::string> line = {std::to_string(budgets[b])};
    for (const ScorerCurves& c : curves) {
      for (const auto* v : {&c.error, &c.roll, &c.pitch, &c.yaw}) line.push_back(Cell((*v)[b], 3));
      line.push_back(Cell(c.share[b], 3));
    }
    t.rows.push_back(std::move(line));
  }
  return t;
}

/// The box-weighted mean of a per-row clutter mean over `rows`.
std::optional<double> BoxWeightedMean(const kit::RowRefs& rows, const kit::ValueField& field) {
  double sum = 0, weight = 0;
  for (const ResultRow* row : rows) {
    const auto v = field.Get(*row);
    const double n = Rows().box_frames.Get(*row).value_or(0.0);
    if (!v || n <= 0) continue;
    sum += *v * n;
    weight += n;
  }
  return weight > 0 ? std::optional<double>(sum / weight) : std::nullopt;
}

/// Clutter metrics: per scorer and budget the share and count of samples locked on the box, the
/// samples (the claims' n), and over all rows the box's mean shares and the frames without a box.
reports::Table ClutterReport(const kit::RowIndex& index, const P05Params& p, const std::vector<std::string>& scorers,
                             const std::vector<ScorerCurves>& curves, kit::MetricSink* sink) {
  const P05Rows& f = Rows();
  reports::Table t;
  t.id = "clutter";
  t.title = "Off-axis box at a target share " + reports::FormatNumber(p.clutter.box_share) +
            " of the image: per scorer and budget K the share of samples nearer the box's frame than the room's, "
            "and the mean error to the room's frame (deg)";
  t.columns = {"scorer", "K", "samples", "locked_box", "locked_box_count", "error_deg (room)"};
  kit::RowRefs all;
  for (size_t s = 0; s < scorers.size(); ++s) {
    const kit::RowRefs ok = index.AllOk(scorers[s]);
    if (s == 0) all = ok;
    const double samples = kit::Sum(ok, f.samples);
    sink->Add("samples/" + scorers[s], samples, Direction::kHigherIsBetter);
    const auto locked = WeightedMeans(ok, f.locked_box, p.budgets);
    for (size_t b = 0; b < p.budgets.size(); ++b) {
      const std::string key = BudgetKey(p.budgets[b]);
      double count = 0;
      for (const ResultRow* row : ok) count += f.locked_box_count.At(f.locked_box_count.prefix() + key).Get(*row).value_or(0.0);
      const std::string k = "@K" + std::to_string(p.budgets[b]) + "/" + scorers[s];
      if (locked[b]) sink->Add("locked_box" + k, *locked[b], Direction::kLowerIsBetter);
      sink->Add("locked_box_count" + k, count, Direction::kLowerIsBetter);
      t.rows.push_back({scorers[s], std::to_string(p.budgets[b]), reports::FormatFixed(samples, 0), Cell(locked[b], 3),
                        reports::FormatFixed(count, 0), Cell(curves[s].error[b], 3)});
    }
  }
  // Box columns are the trial's, repeated on each scorer's row: read them from one scorer's rows.
  sink->Add("box_frames", kit::Sum(all, f.box_frames), Direction::kHigherIsBetter);
  sink->Add("unplaced_frames", kit::Sum(all, f.unplaced_frames), Direction::kLowerIsBetter);
  for (const auto* field : {&f.box_pixel_share, &f.box_normal_share, &f.box_side_m}) {
    if (const auto v = BoxWeightedMean(all, *field)) sink->Add(field->key(), *v, Direction::kHigherIsBetter);
  }
  return t;
}

/// The kinds of tour the file has apart: {"/manhattan", "/quasi"} when it has both, else none.
std::vector<std::string> KindSuffixes(const P05Params& p) {
  bool quasi = false, manhattan = false;
  for (const auto& s : p.sequences) (s.building.IsManhattan() ? manhattan : quasi) = true;
  if (quasi && manhattan) return {"/manhattan", "/quasi"};
  return {};
}

}  // namespace

std::vector<std::string> P05MetricNames(const P05Params& p) {
  std::vector<std::string> names;
  std::vector<std::string> suffixes = {""};
  for (const std::string& k : KindSuffixes(p)) suffixes.push_back(k);
  for (p05::Scorer s : p.scorers) {
    for (const std::string& suffix : suffixes) {
      for (int k : p.budgets) {
        names.push_back(ErrorMetric(k, ScorerName(s)) + suffix);
        names.push_back(ShareMetric(k, ScorerName(s)) + suffix);
      }
      names.push_back(ReadOffMetric(ScorerName(s)) + suffix);
    }
    if (!p.clutter.enabled) continue;
    names.push_back("samples/" + ScorerName(s));
    for (int k : p.budgets) {
      names.push_back("locked_box@K" + std::to_string(k) + "/" + ScorerName(s));
      names.push_back("locked_box_count@K" + std::to_string(k) + "/" + ScorerName(s));
    }
  }
  if (p.clutter.enabled) {
    for (const char* n : {"box_frames", "unplaced_frames", "box_pixel_share", "box_normal_share", "box_side_m"}) names.push_back(n);
  }
  return names;
}

Status AggregateP05Rows(const std::vector<ResultRow>& rows, const P05Params& p, reports::ExperimentReport* report) {
  const P05Rows& f = Rows();
  const kit::RowIndex index(rows, &f.group);
  std::map<std::string, bool> quasi_group;
  for (const auto& s : p.sequences) quasi_group[s.name] = !s.building.IsManhattan();
  std::vector<std::string> scorers;
  for (p05::Scorer s : p.scorers) scorers.push_back(ScorerName(s));
  // Per scorer the curves over its rows of one kind ("" every tour).
  auto curves_of = [&](const std::string& suffix) {
    std::vector<ScorerCurves> curves;
    for (const std::string& scorer : scorers) {
      kit::RowRefs ok;
      for (const ResultRow* row : index.AllOk(scorer)) {
        const bool quasi = quasi_group[f.group.Get(*row)];
        if (suffix.empty() || quasi == (suffix == "/quasi")) ok.push_back(row);
      }
      curves.push_back({WeightedMeans(ok, f.error_deg, p.budgets), WeightedMeans(ok, f.roll_deg, p.budgets),
                        WeightedMeans(ok, f.pitch_deg, p.budgets), WeightedMeans(ok, f.yaw_deg, p.budgets),
                        WeightedMeans(ok, f.share, p.budgets)});
    }
    return curves;
  };
  kit::MetricSink sink(report);
  reports::LineChartFigure chart;
  chart.id = "fig8_error_vs_budget";
  chart.title = "Fig. 8: mean Manhattan error vs hypotheses K";
  chart.x_label = "hypotheses K";
  chart.y_label = "mean error (deg)";
  const std::vector<ScorerCurves> all = curves_of("");
  AddMetricsAndChart(p.budgets, scorers, all, "", &sink, &chart);
  report->tables.push_back(Fig8Table(p.budgets, scorers, all, p.share_deg, ""));
  for (const std::string& suffix : KindSuffixes(p)) {
    const std::vector<ScorerCurves> kind = curves_of(suffix);
    AddMetricsAndChart(p.budgets, scorers, kind, suffix, &sink, &chart);
    report->tables.push_back(Fig8Table(p.budgets, scorers, kind, p.share_deg, suffix.substr(1)));
  }
  if (!chart.series.empty()) report->line_charts.push_back(std::move(chart));
  if (p.clutter.enabled) report->tables.push_back(ClutterReport(index, p, scorers, all, &sink));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p05fam
