// The result model: everything a report, a merge or a comparison reads. Reports depend only on this
// (DESIGN.md "Dependencies point one way"). Experiments fill it; writers in reports/ serialise it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "reports/json_value.h"

namespace perceptbench::reports {

/// Outcome of one (trial, method) sample. kFailed rows carry a message; the run goes on.
enum class RowStatus { kOk, kFailed, kSkipped };
const char* ToString(RowStatus s);                       // "ok", "failed", "skipped"
std::optional<RowStatus> ParseRowStatus(const std::string& s);

/// One row of results.csv: one sample (trial) and one method.
struct ResultRow {
  std::string trial_id;  // stable, e.g. "model=mug_01/view=17"; unique per method within an experiment
  std::string method;    // registered snake_case name ("-" where a family has no method, e.g. sanity)
  RowStatus status = RowStatus::kOk;
  std::string message;                          // why it failed or was skipped
  std::map<std::string, std::string> labels;    // categorical columns (model, class, predicted, ...)
  std::map<std::string, double> values;         // per-sample metrics (deterministic given the seed)
  std::map<std::string, double> timings_ms;     // per-stage wall times; excluded from determinism checks
};

/// Which way is good for a metric; compare flags moves in the bad direction only.
enum class Direction { kHigherIsBetter, kLowerIsBetter };
const char* ToString(Direction d);  // "higher_is_better", "lower_is_better"
std::optional<Direction> ParseDirection(const std::string& s);

/// A headline number of the experiment (aggregated over rows), checked by `perceptbench compare`.
struct Metric {
  std::string name;          // e.g. "accuracy", "recognition_rate/mug"
  double value = 0.0;
  Direction direction = Direction::kHigherIsBetter;
  double tolerance = 0.0;    // absolute, from the experiment file's regression tolerances
  bool is_timing = false;    // timings compare by ratio of medians past `timing_noise_ratio`
  std::vector<double> repeats;  // timings: one value per repeat (median is `value`)
};

/// Paper value next to ours, for the "published vs reproduced" table of the report.
struct Comparison {
  std::string quantity;              // e.g. "Table I, mug, recognition rate"
  std::optional<double> published;   // absent where the paper gives no number
  std::optional<double> ours;        // absent where we could not measure it
  std::string unit;                  // "%", "ms", "mm", ...
  std::string note;                  // what our stand-in data changes, per row if needed
  std::string metric;                // the metric `ours` is (paper.published's `metric`); "" when none
  // Our 95 % interval of `ours`, in `unit`, where the family reports one for the metric (reports/gap_audit.h).
  std::optional<double> ours_low, ours_high;
  // Why ours differs from the paper (the experiment file's `why:`): kind bug_fixed | protocol | stand_in |
  // open, "" when the file gives none; `why` is the line that says it.
  std::string why_kind;
  std::string why;
};

/// A CSV table in the paper's own layout (tables/<id>.csv).
struct Table {
  std::string id;     // file stem, snake_case
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// Figures the HTML report draws (Vega-Lite). Typed so every report draws them the same way.
struct ConfusionMatrixFigure {
  std::string id, title;
  std::vector<std::string> labels;       // class names, row = truth, column = prediction
  std::vector<std::vector<double>> counts;
};
struct LineSeries {
  std::string name;
  std::vector<double> x, y;
};
struct LineChartFigure {
  std::string id, title, x_label, y_label;
  std::vector<LineSeries> series;
  std::vector<LineSeries> published;     // drawn dashed: the paper's curve where it gives one
};
struct BarChartFigure {
  std::string id, title, value_label;    // e.g. timing bars: label -> median ms (p90 as error bar)
  std::vector<std::string> labels;
  std::vector<double> values;
  std::vector<double> upper;             // optional whisker (e.g. p90); empty or sized like values
};

/// A top-down plot of trajectories over a floor plan (world x, y in metres, equal axis scales): the
/// plan's outlines drawn thin and grey beneath (room polygons, or occupied-cell outlines of an
/// occupancy grid), each path as a line through its points in their order (time order, not sorted by
/// x), e.g. "ground truth" and "estimate". Not written to summary.json (families rebuild it from their
/// trajectory files, as they do images).
struct TrajectoryPlotFigure {
  std::string id, title;
  std::vector<LineSeries> floor_plan;  // one closed outline per series (first point repeated or not)
  std::vector<LineSeries> paths;
};

/// A picture a trial wrote as an artifact (e.g. a reconstructed network), shown in report.html. Not
/// written to summary.json (families rebuild it from rows when they aggregate).
struct ImageFigure {
  std::string id, title, caption;
  std::string path;  // the image file, relative to the experiment folder ("artifacts/<trial>/x.png")
};

/// One picture of a gallery: a trial's scene with the estimates drawn over it (a per-trial artifact).
struct GalleryItem {
  std::string title;      // e.g. "scene=03, cvfh_n5"
  std::string caption;    // the numbers of the picture ("2 of 5 objects correct")
  std::string picture;    // full-size image, relative to the experiment folder ("artifacts/<trial>/x.png")
  std::string thumbnail;  // its small copy, the same way
  double badness = 0.0;   // larger = worse; the gallery shows the worst first (Gallery::order)
};

/// Pictures of the trials, worst first (reports/gallery.h draws it in report.html). Not in
/// summary.json (families rebuild it from rows when they aggregate).
struct Gallery {
  std::string id, title;
  std::string order;   // how badness is defined, shown on the page ("most objects not recognised first")
  std::string legend;  // what the colours mean
  std::vector<GalleryItem> items;  // in plan order; the page sorts them by badness (stable)
};

/// A trial's log of library console output (artifacts/<trial>/log.txt), linked from report.html.
struct TrialLog {
  std::string trial_id;
  std::string path;  // relative to the experiment folder
};

/// What our numbers say about a claim of the paper.
enum class ClaimVerdict { kConfirmed, kRefuted, kInconclusive };
const char* ToString(ClaimVerdict v);  // "confirmed", "refuted", "inconclusive"
std::optional<ClaimVerdict> ParseClaimVerdict(const std::string& s);

/// A claim of the paper checked against our numbers, with the quantity that decides it: e.g. the
/// difference of two recognition rates and its 95 % interval (experiments/families/kit/claims.h).
struct Claim {
  std::string id;         // snake_case, unique in the experiment
  std::string statement;  // the paper's claim in one sentence, with where it says so ("Sec. IV: ...")
  ClaimVerdict verdict = ClaimVerdict::kInconclusive;
  std::string evidence;  // the numbers that decide it, in words ("CVFH 26/31 vs VFH 21/31: +16.1 points")
  std::optional<double> deciding_value;               // e.g. the difference, in `unit`
  std::optional<double> interval_low, interval_high;  // its interval where there is one
  std::string unit;
};

/// One method of a head-to-head comparison (experiments/families/kit/head_to_head.h) over its paired
/// trials.
struct HeadToHeadMethod {
  std::string method;
  int trials = 0;                                      // paired trials (rows ok or failed)
  std::optional<double> accuracy;                      // correct / trials, a failed row counts as wrong
  std::optional<double> accuracy_low, accuracy_high;   // Wilson 95 % interval of the accuracy
  std::vector<std::optional<double>> median_errors;    // one per HeadToHead::error_fields, over ok rows
};

/// One class (value of HeadToHead::class_field) of a head-to-head: every quantity for every method.
struct HeadToHeadClass {
  std::string label;
  int trials = 0;
  // values[q][m]: quantity q (HeadToHead::quantities) of method m; absent where it has no ok row.
  std::vector<std::vector<std::optional<double>>> values;
};

/// A paired test of two methods on one quantity over the trials both have.
struct PairedTest {
  std::string quantity;  // the correctness field or an error field of the rows
  std::string method_a, method_b;
  std::string test;      // "McNemar exact", "Wilcoxon signed-rank exact" or "... normal approx."
  int pairs = 0;         // McNemar: paired trials; Wilcoxon: pairs with a non-zero difference
  // McNemar: b, c = trials only A / only B got right; Wilcoxon: W+, W- = rank sums of the pairs where
  // A's / B's error is the larger.
  double stat_a = 0.0, stat_b = 0.0;
  double effect = 0.0;   // McNemar: accuracy A - accuracy B; Wilcoxon: median of error A - error B
  std::string effect_unit;
  double p = 1.0;        // two-sided
  double p_holm = 1.0;   // Holm-adjusted over the tests of the same quantity
  std::string favours;   // the better method where p_holm < 0.05, else ""
};

/// Methods side by side on identical trials: summary per method, per-class rows, paired tests. Built
/// from the rows when the report is; its numbers are also written as tables/head_to_head_*.csv.
struct HeadToHead {
  std::vector<std::string> methods;
  std::string correct_field;              // "" when correctness is not compared
  std::vector<std::string> error_fields;  // per-trial errors, lower is better
  std::vector<std::string> error_units;   // one per error field ("deg", "mm", "")
  std::string class_field;                // the row label of the per-class rows; "" for none
  int trials = 0;                         // trials with a row of every method
  std::vector<HeadToHeadMethod> summary;  // in `methods` order
  std::vector<std::string> quantities;    // "accuracy" (with a correctness field), then "median <error>"
  std::vector<std::string> quantity_units;
  std::vector<HeadToHeadClass> classes;   // sorted by label
  std::vector<PairedTest> tests;          // every pair of methods, per quantity
};

/// How many rows of each status an experiment has.
struct RowCounts {
  int total = 0, ok = 0, failed = 0, skipped = 0;
};

/// Everything one experiment produced: what reports/ writes to its output folder.
struct ExperimentReport {
  std::string id;            // experiment id from its YAML file
  std::string title;
  std::string citation;      // paper citation
  std::string source;        // "Table I", "Fig. 5", ...
  std::string task_family;
  std::string suite;         // "default" (a paper's table, figure or claim) or "nightly" (beyond); "" if unrecorded
  std::string stand_in_note; // how our data differs from the paper's
  std::vector<ResultRow> rows;
  std::vector<Metric> metrics;
  std::vector<Comparison> comparisons;
  std::vector<Claim> claims;
  std::vector<Table> tables;
  std::vector<ConfusionMatrixFigure> confusion_matrices;
  std::vector<LineChartFigure> line_charts;
  std::vector<BarChartFigure> bar_charts;
  std::vector<ImageFigure> images;
  std::vector<Gallery> galleries;
  std::vector<TrajectoryPlotFigure> trajectory_plots;
  // From the experiment file's `head_to_head:` block; shown first in report.html. Not in summary.json
  // (its numbers are in the head_to_head_* tables).
  std::optional<HeadToHead> head_to_head;
  // Row label columns that hold artifact paths (relative to the experiment folder); report.html links
  // them. Set from the family's row schema when the report is built; not in summary.json.
  std::vector<std::string> artifact_columns;
  // The trials that wrote a log.txt artifact, in plan order; set by the runner when it writes the
  // report (it looks in the experiment folder); not in summary.json.
  std::vector<TrialLog> trial_logs;
  // A JSON object: git, build, libraries, GL, CPU, seeds, config hash, argv (*provenance is the json).
  JsonValue provenance;
  // Row counts recorded in summary.json, set by ReadSummaryJson so readers that skip results.csv
  // (ReadOptions::read_rows = false, e.g. index and compare) still know them. Writers ignore it:
  // counts are always recomputed from `rows`.
  std::optional<RowCounts> summary_row_counts;
};

/// Counts of `rows`; when `rows` is empty and summary_row_counts is set, those instead.
RowCounts CountRows(const ExperimentReport& report);

/// The size the experiment ran at (perceptbench run --size): provenance run.size ("quick", "default",
/// "full"), or "quick" / "full" from run.quick where a summary predates named sizes; "" when neither
/// is recorded.
std::string RunSizeOf(const ExperimentReport& report);
/// Wall time of the run in seconds, from provenance run.started_utc and run.finished_utc (ISO 8601,
/// whole seconds); nullopt when either is missing or unreadable.
std::optional<double> RunSecondsOf(const ExperimentReport& report);

}  // namespace perceptbench::reports
