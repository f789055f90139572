// report.html (one experiment) and index.html (many), self-contained: the chart library is inlined
// (chart_assets.h), there are no external links besides the relative links between reports, and a
// Content-Security-Policy forbids any network access. Every string is HTML-escaped; chart specs are
// embedded as JSON with <, > and & escaped. Charts are Vega-Lite specs rendered by vega-embed into
// <div class="chart" data-chart="..."> containers; when all have rendered the page sets
// <body data-charts="done"> ("failed" if any did not), which tests/reports/check_report_in_browser.js
// waits for.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/history.h"
#include "reports/result_model.h"

namespace perceptbench::reports {

/// The report.html text. `results_sha256` is the hash of the results.csv it was built from (shown in
/// the page, reliability.md G12). A banner states the run size (RunSizeOf); in a quick run the
/// published-vs-ours and claim rows are greyed and labelled "smoke configuration, not comparable".
/// Numbers are for people (FormatForPeople, with units); results.csv, tables/*.csv and summary.json
/// keep full precision. A provenance member "warnings" (array of strings, e.g. a Debug-build
/// warning) is shown at the top of the page; all other provenance is listed as a key/value table.
/// The galleries (reports/gallery.h) show thumbnails worst first, linking to the full-size pictures, and
/// the trials' log.txt files are linked; images load only from the page's own folder (CSP img-src 'self').
Result<std::string> RenderReportHtml(const ExperimentReport& report, const std::string& results_sha256);

struct IndexOptions {
  std::string title = "perceptbench results";
  /// Relative link of each experiment's report by id; an id not listed links to "<id>/report.html".
  std::map<std::string, std::string> links;
  /// At most this many headline numbers per experiment in the index table.
  int max_headline_numbers = 4;
  /// At most this many metrics per experiment in the history chart (non-timing metrics, by name).
  int max_history_metrics = 8;
};

/// The index.html text, a dashboard (reports/index_html.cpp): a summary line (tables, papers, sizes,
/// claims by verdict, failed rows, run time), the run size's banner, then one table per paper (the id's
/// first part) with a row per experiment: its size, the paper-vs-ours differences of its headline
/// numbers (not in a quick run: "smoke configuration, not comparable"; its first non-timing metrics
/// where it has no published values), each claim's verdict with its deciding value and interval, run
/// time, rows and failed rows, and under it the paper's claims folded (statement, verdict, evidence; the
/// rows of claims/<paper>_claims.csv); plus one nightly history chart per experiment when `history` is non-empty.
Result<std::string> RenderIndexHtml(const std::vector<ExperimentReport>& reports,
                                    const std::vector<HistoryRow>& history, const IndexOptions& options = {});
/// Writes <out_dir>/index.html atomically, and each paper's claims table (reports/paper_claims.h) to
/// <out_dir>/claims/<paper>_claims.csv.
Status WriteIndexHtml(const std::string& out_dir, const std::vector<ExperimentReport>& reports,
                      const std::vector<HistoryRow>& history = {}, const IndexOptions& options = {});

/// A timing bar chart (median with p90 whisker, in ms) from a report's timing metrics: value = the
/// metric's value (its median), upper = p90 of its repeats (absent when it has none). Returns a figure
/// with no labels when there are no timing metrics.
BarChartFigure MakeTimingBarChart(const std::vector<Metric>& metrics, const std::string& id = "timings",
                                  const std::string& title = "Per-stage time (median, p90 whisker)");

/// The shared page skeleton (head, CSS, CSP, chart driver) around `body_html`; `chart_specs` maps
/// container ids to Vega-Lite specs. Used by report.html, index.html and compare.html.
std::string RenderPage(const std::string& title, const std::string& body_html,
                       const std::map<std::string, nlohmann::json>& chart_specs);

}  // namespace perceptbench::reports
