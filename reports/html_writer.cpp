#include "reports/html_writer.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "reports/chart_assets.h"
#include "reports/csv_writer.h"
#include "reports/file_io.h"
#include "reports/gallery.h"
#include "reports/gap_audit.h"
#include "reports/html_parts.h"
#include "reports/json_writer.h"
#include "reports/text_format.h"

namespace perceptbench::reports {
namespace {

using nlohmann::json;

using html::BarSpec;
using html::ChartSet;
using html::ChartsMissingNote;
using html::ComparisonSpecs;
using html::ConfusionSpec;
using html::LineSpec;
using html::H;
using html::People;
using html::Th;

constexpr const char* kCss = R"css(
:root { --fg:#1d2330; --muted:#5b6474; --line:#d9dee7; --bg:#ffffff; --soft:#f4f6fa; --bad:#b3261e;
        --good:#1b7f3b; --warn:#8a5a00; }
* { box-sizing: border-box; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: var(--fg);
       background: var(--bg); margin: 0; padding: 24px 32px 64px; max-width: 1200px; }
h1 { font-size: 22px; margin: 0 0 4px; }
h2 { font-size: 17px; margin: 32px 0 8px; padding-bottom: 4px; border-bottom: 1px solid var(--line); }
h3 { font-size: 14px; margin: 18px 0 6px; }
.meta { color: var(--muted); margin: 0 0 2px; }
nav { margin: 12px 0 0; font-size: 13px; }
nav a { margin-right: 14px; }
a { color: #1f5fbf; text-decoration: none; } a:hover { text-decoration: underline; }
table { border-collapse: collapse; margin: 6px 0 12px; font-size: 13px; }
th, td { border: 1px solid var(--line); padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: var(--soft); font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.note { background: #fff8e6; border: 1px solid #f0d999; padding: 8px 12px; border-radius: 4px; }
.warn { color: var(--warn); }
.bad { color: var(--bad); font-weight: 600; } .good { color: var(--good); font-weight: 600; }
.chart { margin: 8px 0 20px; min-height: 40px; }
.charts-missing { color: var(--warn); border: 1px dashed var(--warn); padding: 6px 10px; }
code, pre { font-family: ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; font-size: 12px; }
pre { background: var(--soft); padding: 8px; overflow-x: auto; }
details summary { cursor: pointer; color: var(--muted); }
.verdict-regressed { background: #fde8e6; } .verdict-improved { background: #e6f4ea; }
.verdict-missing { background: #fff4d6; } .verdict-new { background: #eef3fd; }
.size-banner { margin: 12px 0; padding: 8px 12px; border-radius: 4px; border: 1px solid var(--line);
               background: var(--soft); }
.size-banner.size-quick { background: #eeeeee; border-color: #b8b8b8; color: #444; }
.size { font-size: 12px; padding: 1px 6px; border-radius: 8px; background: var(--soft); white-space: nowrap; }
.size-quick { color: #666; } span.size-quick { background: #e4e4e4; }
tr.smoke td { color: #8a8f98; background: #f5f5f5; }
.smoke-label { color: #6b7078; font-style: italic; }
td.verdict.confirmed, .verdict-badge.confirmed { color: var(--good); font-weight: 600; }
td.verdict.refuted, .verdict-badge.refuted { color: var(--bad); font-weight: 600; }
td.verdict.inconclusive, .verdict-badge.inconclusive { color: var(--warn); }
.summary-line { font-size: 15px; margin: 8px 0 16px; }
.why-kind { font-weight: 600; }
details.raw { margin: 6px 0; }
details.long-table, details.metric-details { margin: 10px 0; }
details.long-table > summary { font-weight: 600; color: var(--fg); }
table.metric-grid th small { color: var(--muted); font-weight: 400; }
.gallery { display: flex; flex-wrap: wrap; gap: 10px; }
figure.thumb { margin: 0; width: 204px; font-size: 12px; }
figure.thumb img { width: 200px; border: 1px solid var(--line); }
)css";

// Runs every chart; marks <body data-charts> when all settled so tests can wait for it.
constexpr const char* kDriver = R"js(
(function () {
  var specs = JSON.parse(document.getElementById('pb-chart-specs').textContent);
  var ids = Object.keys(specs);
  var failed = 0;
  var jobs = ids.map(function (id) {
    var el = document.getElementById(id);
    return vegaEmbed(el, specs[id], {actions: false, renderer: 'svg', mode: 'vega-lite'})
      .catch(function (err) {
        failed++;
        el.textContent = 'This chart failed to render: ' + err;
        console.error('perceptbench chart ' + id + ' failed: ' + err);
      });
  });
  Promise.all(jobs).then(function () {
    document.body.setAttribute('data-charts', failed ? 'failed' : 'done');
  });
})();
)js";

// Inline <script> content must not contain "</script"; minified libraries never should, but make sure.
std::string ScriptSafe(std::string_view js) {
  std::string s(js);
  size_t pos = 0;
  while ((pos = s.find("</script", pos)) != std::string::npos) {
    s.replace(pos, 2, "<\\/");
    pos += 3;
  }
  return s;
}

constexpr size_t kMaxListedDataFiles = 50;  // provenance.data.files rows shown; summary.json has all

std::string ProvenanceBlock(const json& provenance) {
  std::string s;
  const auto flat = FlattenJson(provenance);
  if (provenance.empty() || flat.empty()) return "<p class=\"warn\">No provenance recorded.</p>\n";
  s += "<table>\n" + Th({"key", "value"});
  const auto data = provenance.find("data");
  const bool many_files = data != provenance.end() && data->is_object() && data->contains("files") &&
                          (*data)["files"].is_array() && (*data)["files"].size() > kMaxListedDataFiles;
  if (many_files) {
    s += "<tr><td><code>data.files</code></td><td>" + std::to_string((*data)["files"].size()) +
         " files: see summary.json</td></tr>\n";
  }
  for (const auto& [k, v] : flat) {
    if (many_files && k.rfind("data.files[", 0) == 0) continue;
    s += "<tr><td><code>" + H(k) + "</code></td><td>" + H(v) + "</td></tr>\n";
  }
  s += "</table>\n";
  return s;
}

constexpr size_t kMaxListedFailures = 200;

// Links to the per-trial artifacts the rows name (report.artifact_columns): one line per row that has
// any, paths relative to the experiment folder (where report.html is).
std::string ArtifactLinks(const ExperimentReport& report) {
  std::string t;
  size_t files = 0, rows = 0;
  for (const ResultRow& r : report.rows) {
    std::string cells;
    bool any = false;
    for (const std::string& column : report.artifact_columns) {
      auto it = r.labels.find(column);
      const bool has = it != r.labels.end() && !it->second.empty();
      files += has;
      any = any || has;
      cells += "<td>" + (has ? "<a href=\"" + H(it->second) + "\">" + H(column) + "</a>" : std::string()) + "</td>";
    }
    rows += any;
    if (any) t += "<tr><td><code>" + H(r.trial_id) + "</code></td><td>" + H(r.method) + "</td>" + cells + "</tr>\n";
  }
  if (files == 0) return "";
  std::string head = "<tr><th>trial</th><th>method</th>";
  for (const std::string& column : report.artifact_columns) head += "<th>" + H(column) + "</th>";
  return html::MaybeFolded("Artifacts <small>(" + std::to_string(files) +
                               " files written by the trials, one folder per trial under <code>artifacts/</code>)</small>",
                           "<table>\n" + head + "</tr>\n" + t + "</table>\n", rows);
}

// Title, what it reproduces, the size banner, provenance warnings and the stand-in note.
std::string ReportHeader(const ExperimentReport& report, const std::string& results_sha256) {
  const std::string title = report.title.empty() ? report.id : report.title;
  std::string b = "<header>\n<h1>" + H(title) + "</h1>\n";
  b += "<p class=\"meta\">Experiment <code>" + H(report.id) + "</code>";
  if (!report.task_family.empty()) b += " &middot; task family " + H(report.task_family);
  if (report.suite == "nightly") b += " &middot; nightly suite (not one of the paper's tables: a check or study beyond it)";
  b += "</p>\n";
  if (!report.citation.empty() || !report.source.empty()) {
    b += "<p class=\"meta\">Reproduces " + H(report.source) + (report.source.empty() ? "" : " of ") +
         H(report.citation) + "</p>\n";
  }
  b += "<p class=\"meta\">Built from <code>results.csv</code> sha256 <code>" + H(results_sha256) + "</code></p>\n";
  b += std::string("<nav>") + (report.head_to_head ? "<a href=\"#head-to-head\">Head-to-head</a>" : "") +
       "<a href=\"#published\">Published vs ours</a><a href=\"#figures\">Figures</a>" +
       (report.galleries.empty() ? "" : "<a href=\"#gallery\">Gallery</a>") + "<a href=\"#metrics\">Metrics</a>"
       "<a href=\"#tables\">Tables</a><a href=\"#rows\">Rows</a><a href=\"#provenance\">Provenance</a></nav>\n"
       "</header>\n";
  b += html::SizeBanner(RunSizeOf(report));
  // Provenance warnings (e.g. "Debug build: timings are not representative", reliability.md G10).
  const auto warnings = report.provenance->find("warnings");
  if (warnings != report.provenance->end() && warnings->is_array() && !warnings->empty()) {
    b += "<div class=\"note warn\"><b>Warnings</b><ul>";
    for (const auto& w : *warnings) {
      b += "<li>" + H(w.is_string() ? w.get<std::string>() : w.dump()) + "</li>";
    }
    b += "</ul></div>\n";
  }
  b += "<h2 id=\"stand-in\">Stand-in data</h2>\n<div class=\"note\">" +
       (report.stand_in_note.empty() ? std::string("No note on how the data differs from the paper's.")
                                     : H(report.stand_in_note)) +
       "</div>\n";
  return b;
}

// The "why" cell of a published-vs-ours row (reports/gap_audit.h): the experiment file's why with its
// kind, "large gap" in front where the rule calls the difference large, "unexplained gap" where it is
// large and the file says nothing. A quick run assesses no gap.
std::string WhyCell(const Comparison& c, bool smoke) {
  const bool large = !smoke && IsLargeGap(c);
  if (c.why_kind.empty()) {
    return large ? "<span class=\"bad\" data-gap=\"unexplained\">unexplained gap</span>" : "&ndash;";
  }
  return std::string(large ? "<span class=\"warn\" data-gap=\"explained\">large gap</span> " : "") +
         "<span class=\"why-kind\" data-why=\"" + H(c.why_kind) + "\">" + H(c.why_kind) + "</span>: " + H(c.why);
}

// Ours with our 95 % interval below it where the family reports one.
std::string OursCell(const Comparison& c) {
  std::string s = People(c.ours, c.unit);
  if (c.ours_low && c.ours_high) s += "<br><small>" + html::Interval(*c.ours_low, *c.ours_high, c.unit) + "</small>";
  return s;
}

// Published vs ours: one row per value, numbers with their unit, and why they differ. In a quick (smoke)
// run the rows are greyed and say they are not comparable, and no chart draws them.
std::string PublishedSection(const std::vector<Comparison>& comparisons, bool smoke, ChartSet* charts) {
  std::string b = "<h2 id=\"published\">Published vs ours</h2>\n";
  if (comparisons.empty()) return b + "<p>This experiment has no published values to compare with.</p>\n";
  if (smoke) {
    b += "<p class=\"smoke-label\">Quick run: " + std::string(html::kSmokeLabel) +
         ". The paper's values are listed for reference only.</p>\n";
  }
  b += std::string("<table class=\"published") + (smoke ? " smoke" : "") + "\">\n" +
       Th({"quantity", "paper", "ours", "difference (ours &minus; paper)", "relative", "note", "why"});
  for (const Comparison& c : comparisons) {
    std::string diff = "&ndash;", rel = "&ndash;";
    if (smoke) {
      diff = std::string("<span class=\"smoke-label\">") + html::kSmokeLabel + "</span>";
    } else if (c.published && c.ours) {
      const double d = *c.ours - *c.published;
      diff = html::SignedPeople(d, c.unit);
      if (*c.published != 0 && std::isfinite(d)) rel = html::SignedPeople(100.0 * d / std::fabs(*c.published), "%");
    }
    b += std::string("<tr") + (smoke ? " class=\"smoke\"" : "") + "><td>" + H(c.quantity) + "</td><td class=\"num\">" +
         People(c.published, c.unit) + "</td><td class=\"num\">" + OursCell(c) + "</td><td class=\"num\">" + diff +
         "</td><td class=\"num\">" + rel + "</td><td>" + H(c.note) + "</td><td>" + WhyCell(c, smoke) + "</td></tr>\n";
  }
  b += "</table>\n";
  if (!smoke) {
    for (auto& [unit, spec] : ComparisonSpecs(comparisons)) b += charts->Add(spec, "comparison");
  }
  return b;
}

// Claims of the paper and what our numbers say: the verdict, the deciding value and its interval.
std::string ClaimsSection(const std::vector<Claim>& claims, bool smoke) {
  if (claims.empty()) return "";
  std::string b = "<h2 id=\"claims\">Claims</h2>\n";
  if (smoke) b += "<p class=\"smoke-label\">Quick run: " + std::string(html::kSmokeLabel) + ".</p>\n";
  b += std::string("<table class=\"claims") + (smoke ? " smoke" : "") + "\">\n" +
       Th({"claim", "verdict", "deciding value", "95 % interval", "evidence"});
  for (const Claim& c : claims) {
    const std::string interval = c.interval_low && c.interval_high
                                     ? html::Interval(*c.interval_low, *c.interval_high, c.unit)
                                     : std::string("&ndash;");
    b += std::string("<tr") + (smoke ? " class=\"smoke\"" : "") + "><td>" + H(c.statement) +
         "</td><td class=\"verdict " + ToString(c.verdict) + "\">" + ToString(c.verdict) + "</td><td class=\"num\">" +
         (c.deciding_value ? html::SignedPeople(*c.deciding_value, c.unit) : "&ndash;") + "</td><td class=\"num\">" +
         interval + "</td><td>" + H(c.evidence) + "</td></tr>\n";
  }
  return b + "</table>\n";
}

// Metrics: method x metric tables, then every metric with its direction, tolerance and repeats (folded).
std::string MetricsSection(const std::vector<Metric>& metrics) {
  std::string b = "<h2 id=\"metrics\">Metrics</h2>\n";
  if (metrics.empty()) return b + "<p>No metrics.</p>\n";
  b += html::MethodMetricTables(metrics);
  b += "<details class=\"metric-details\"><summary>All " + std::to_string(metrics.size()) +
       " metrics, one row each (direction, regression tolerance, repeats)</summary>\n<table>\n" +
       Th({"metric", "value", "better", "tolerance", "kind", "repeats", "p90 of repeats"});
  for (const Metric& m : metrics) {
    const std::string unit = html::MetricUnit(m);
    const double p90 = Percentile(m.repeats, 90.0);
    b += "<tr><td>" + H(m.name) + "</td><td class=\"num\">" + People(m.value, unit) + "</td><td>" +
         (m.direction == Direction::kHigherIsBetter ? "higher" : "lower") + "</td><td class=\"num\">" +
         (m.is_timing ? People(m.tolerance) + " (ratio gate)" : People(m.tolerance, unit)) + "</td><td>" +
         (m.is_timing ? "timing" : "accuracy") + "</td><td class=\"num\">" + std::to_string(m.repeats.size()) +
         "</td><td class=\"num\">" + (m.repeats.empty() ? "&ndash;" : People(p90, unit)) + "</td></tr>\n";
  }
  return b + "</table>\n</details>\n";
}

// Tables in the paper's layout; numeric cells in people's numbers (tables/<id>.csv keeps them raw).
// Long tables are folded; the head-to-head tables have their own section.
std::string TablesSection(const ExperimentReport& report) {
  std::string b = "<h2 id=\"tables\">Tables</h2>\n";
  size_t shown = 0;
  for (const Table& t : report.tables) {
    if (report.head_to_head && t.id.rfind("head_to_head_", 0) == 0) continue;
    ++shown;
    std::string table = "<table>\n<tr>";
    for (const auto& c : t.columns) table += "<th>" + H(c) + "</th>";
    table += "</tr>\n";
    for (const auto& row : t.rows) {
      table += "<tr>";
      for (const auto& cell : row) {
        const auto number = ParseNumber(cell);
        const auto pair = number ? std::nullopt : ParseNumberPair(cell);
        if (number) {
          table += "<td class=\"num\">" + People(*number) + "</td>";
        } else if (pair) {
          table += "<td class=\"num\">" + People(pair->first) + " (" + People(pair->second) + ")</td>";
        } else {
          table += "<td>" + H(cell) + "</td>";
        }
      }
      table += "</tr>\n";
    }
    table += "</table>\n";
    const std::string title = H(t.title.empty() ? t.id : t.title) + " <small>(<a href=\"tables/" + H(t.id) +
                              ".csv\">tables/" + H(t.id) + ".csv</a>)</small>";
    b += html::MaybeFolded(title, table, t.rows.size());
  }
  if (shown == 0) b += "<p>No tables.</p>\n";
  return b;
}

std::string FiguresSection(const ExperimentReport& report, ChartSet* charts) {
  std::string b = "<h2 id=\"figures\">Figures</h2>\n";
  if (report.confusion_matrices.empty() && report.line_charts.empty() && report.bar_charts.empty() &&
      report.images.empty() && report.trajectory_plots.empty()) {
    b += "<p>No figures.</p>\n";
  }
  for (const ConfusionMatrixFigure& f : report.confusion_matrices) {
    b += "<h3>" + H(f.title.empty() ? f.id : f.title) + "</h3>\n" + charts->Add(ConfusionSpec(f), "confusion_matrix");
  }
  for (const LineChartFigure& f : report.line_charts) {
    b += "<h3>" + H(f.title.empty() ? f.id : f.title) + "</h3>\n";
    if (!f.published.empty()) b += "<p class=\"meta\">Dashed: the paper's curve.</p>\n";
    b += charts->Add(LineSpec(f), "line_chart");
  }
  for (const BarChartFigure& f : report.bar_charts) {
    b += "<h3>" + H(f.title.empty() ? f.id : f.title) + "</h3>\n";
    if (!f.upper.empty()) b += "<p class=\"meta\">Bars: value; whisker: upper bound (e.g. p90).</p>\n";
    b += charts->Add(BarSpec(f), "bar_chart");
  }
  for (const TrajectoryPlotFigure& f : report.trajectory_plots) {
    b += "<h3>" + H(f.title.empty() ? f.id : f.title) + "</h3>\n" + charts->Add(html::TrajectoryPlotSpec(f), "trajectory_plot");
  }
  for (const ImageFigure& f : report.images) {
    b += "<h3>" + H(f.title.empty() ? f.id : f.title) + "</h3>\n<figure class=\"picture\"><img alt=\"" + H(f.id) +
         "\" src=\"" + H(f.path) + "\">";
    if (!f.caption.empty()) b += "<figcaption class=\"meta\">" + H(f.caption) + "</figcaption>";
    b += "</figure>\n";
  }
  return b;
}

// Rows: counts per method and the failures.
std::string RowsSection(const ExperimentReport& report) {
  const RowCounts all = CountRows(report);
  std::string b = "<h2 id=\"rows\">Rows</h2>\n<p>" + std::to_string(all.total) + " rows: " + std::to_string(all.ok) +
                  " ok, " + (all.failed ? "<span class=\"bad\">" : "<span>") + std::to_string(all.failed) +
                  " failed</span>, " + std::to_string(all.skipped) +
                  " skipped. Per-sample values are in <a href=\"results.csv\">results.csv</a>.</p>\n";
  std::map<std::string, RowCounts> by_method;
  for (const ResultRow& r : report.rows) {
    RowCounts& c = by_method[r.method];
    ++c.total;
    c.ok += r.status == RowStatus::kOk;
    c.failed += r.status == RowStatus::kFailed;
    c.skipped += r.status == RowStatus::kSkipped;
  }
  if (by_method.size() > 1) {
    b += "<table>\n" + Th({"method", "rows", "ok", "failed", "skipped"});
    for (const auto& [method, c] : by_method) {
      b += "<tr><td>" + H(method) + "</td><td class=\"num\">" + std::to_string(c.total) + "</td><td class=\"num\">" +
           std::to_string(c.ok) + "</td><td class=\"num\">" + std::to_string(c.failed) + "</td><td class=\"num\">" +
           std::to_string(c.skipped) + "</td></tr>\n";
    }
    b += "</table>\n";
  }
  if (all.failed + all.skipped == 0) return b;
  std::string table = "<table>\n" + Th({"trial", "method", "status", "message"});
  size_t listed = 0;
  for (const ResultRow& r : report.rows) {
    if (r.status == RowStatus::kOk) continue;
    if (listed++ == kMaxListedFailures) break;
    table += "<tr><td><code>" + H(r.trial_id) + "</code></td><td>" + H(r.method) + "</td><td" +
             (r.status == RowStatus::kFailed ? " class=\"bad\"" : "") + ">" + ToString(r.status) + "</td><td>" +
             H(r.message) + "</td></tr>\n";
  }
  b += html::MaybeFolded("Failed and skipped rows", table + "</table>\n", std::min(listed, kMaxListedFailures));
  if (listed > kMaxListedFailures) {
    b += "<p>Only the first " + std::to_string(kMaxListedFailures) + " are listed; see results.csv.</p>\n";
  }
  return b;
}

}  // namespace

std::string RenderPage(const std::string& title, const std::string& body_html,
                       const std::map<std::string, json>& chart_specs) {
  const ChartAssets& assets = EmbeddedChartAssets();
  std::string s;
  s.reserve(body_html.size() + (chart_specs.empty() ? 0 : assets.vega_js.size() * 2) + 4096);
  s += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // No network at all: everything the page needs is inline. Vega compiles expressions with Function(),
  // hence 'unsafe-eval'.
  s += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline' "
       "'unsafe-eval'; style-src 'unsafe-inline'; img-src 'self' data: blob:; font-src data:\">\n";
  s += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  s += "<title>" + H(title) + "</title>\n<style>" + std::string(kCss) + "</style>\n</head>\n<body>\n";
  s += body_html;
  if (!chart_specs.empty() && assets.available) {
    json specs = json::object();
    for (const auto& [id, spec] : chart_specs) {
      specs[id] = spec;
      // Axis, legend and text labels in people's numbers: 4 significant digits at most, no exponent
      // (Vega's own tick labels of a narrow domain otherwise print "3.750000").
      json& config = specs[id]["config"];
      if (!config.contains("numberFormat")) config["numberFormat"] = ".4~r";
    }
    s += "<script type=\"application/json\" id=\"pb-chart-specs\">" + JsonForScript(specs) + "</script>\n";
    s += "<!-- chart library: " + H(assets.versions) + " (inlined; see reports/assets) -->\n";
    s += "<script>" + ScriptSafe(assets.vega_js) + "\n</script>\n";
    s += "<script>" + ScriptSafe(assets.vega_lite_js) + "\n</script>\n";
    s += "<script>" + ScriptSafe(assets.vega_embed_js) + "\n</script>\n";
    s += "<script>" + std::string(kDriver) + "</script>\n";
  } else {
    // Nothing to wait for.
    s += "<script>document.body.setAttribute('data-charts', '" +
         std::string(chart_specs.empty() || assets.available ? "done" : "unavailable") + "');</script>\n";
  }
  s += "</body>\n</html>\n";
  return s;
}

BarChartFigure MakeTimingBarChart(const std::vector<Metric>& metrics, const std::string& id,
                                  const std::string& title) {
  BarChartFigure f;
  f.id = id;
  f.title = title;
  f.value_label = "time (ms)";
  bool any_upper = false;
  for (const Metric& m : metrics) {
    if (!m.is_timing) continue;
    f.labels.push_back(m.name);
    f.values.push_back(m.value);
    const double p90 = Percentile(m.repeats, 90.0);  // NaN when no repeats
    f.upper.push_back(p90);
    any_upper = any_upper || std::isfinite(p90);
  }
  if (!any_upper) f.upper.clear();
  return f;
}

Result<std::string> RenderReportHtml(const ExperimentReport& report, const std::string& results_sha256) {
  PB_RETURN_IF_ERROR(ValidateReportParts(report));
  PB_RETURN_IF_ERROR(ValidateRows(report.rows));
  const ChartAssets& assets = EmbeddedChartAssets();
  const bool smoke = RunSizeOf(report) == "quick";
  ChartSet charts;
  std::string b = ReportHeader(report, results_sha256);
  if (!assets.available) b += ChartsMissingNote();
  // Charts first (head-to-head, published vs ours, figures), then the numbers, long tables folded.
  if (report.head_to_head) b += html::HeadToHeadSection(*report.head_to_head, &charts);
  b += PublishedSection(report.comparisons, smoke, &charts);
  b += ClaimsSection(report.claims, smoke);
  b += FiguresSection(report, &charts);
  b += GallerySection(report.galleries);
  b += MetricsSection(report.metrics);
  b += TablesSection(report);
  b += RowsSection(report);
  b += ArtifactLinks(report);
  b += TrialLogsSection(report.trial_logs);
  b += "<h2 id=\"provenance\">Provenance</h2>\n<details class=\"raw\" open><summary>Recorded as written to "
       "<code>summary.json</code> (full precision)</summary>\n" +
       ProvenanceBlock(*report.provenance) + "</details>\n";
  b += "<p class=\"meta\">Chart library: " + H(assets.versions) + ".</p>\n";
  const std::string title = report.title.empty() ? report.id : report.title;
  return RenderPage(title + " | perceptbench", b, charts.specs());
}

}  // namespace perceptbench::reports
