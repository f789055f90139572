// Pieces report.html and index.html share: escaping, numbers for people (three significant digits with
// their unit, intervals as [low, high]), table headers, chart containers and the run-size banner; the
// Vega-Lite specs of the typed figures (chart_specs.cpp) and report.html's method x metric tables
// (metric_tables.cpp) and head-to-head section (head_to_head_html.cpp).
// Internal to pb_reports: the public entry points are in html_writer.h.
#pragma once

#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reports/result_model.h"

namespace perceptbench::reports::html {

/// HtmlEscape.
std::string H(std::string_view s);
/// FormatForPeople(v), followed by " <unit>" when `unit` is not empty ("°" attaches without a space);
/// "&ndash;" for an absent value. The unit is escaped.
std::string People(const std::optional<double>& v, const std::string& unit = "");
/// "[low, high] unit" in people's numbers.
std::string Interval(double low, double high, const std::string& unit = "");
/// A difference with its sign ("+16.1 %", "-0.03"), in people's numbers.
std::string SignedPeople(double v, const std::string& unit = "");
/// The unit a metric's name gives (its first part, up to '/' or '@', ends in _mm, _ms, _us, _s, _deg,
/// _pct, or names a rate per second); "ms" for a timing metric without one; "" when the name gives
/// none (fractions such as accuracy, counts).
std::string MetricUnit(const Metric& m);
/// The note a page shows when the chart library was not embedded at build time.
std::string ChartsMissingNote();
/// A duration for people: "42 s", "3 min 05 s", "1 h 02 min".
std::string Duration(double seconds);
/// A header row.
std::string Th(std::initializer_list<const char*> names);

/// The run size a report or the index states: "quick", "default", "full" or "" (not recorded).
/// A banner saying what the size means (class "size-banner size-<size>", data-size="<size>").
std::string SizeBanner(const std::string& size);
/// A size cell or badge: the size name, greyed for quick; "not recorded" for "".
std::string SizeBadge(const std::string& size);
/// What a quick run's published-vs-ours rows say instead of a difference.
inline constexpr const char* kSmokeLabel = "smoke configuration, not comparable";

/// Registers Vega-Lite specs and hands out their containers (<div class="chart" data-chart=kind>).
class ChartSet {
 public:
  /// Returns the container for `spec`, registering it.
  std::string Add(nlohmann::json spec, const std::string& kind);
  const std::map<std::string, nlohmann::json>& specs() const { return specs_; }

 private:
  std::map<std::string, nlohmann::json> specs_;
};

/// Vega-Lite specs of the typed figures (chart_specs.cpp).
nlohmann::json ConfusionSpec(const ConfusionMatrixFigure& f);
nlohmann::json LineSpec(const LineChartFigure& f);
nlohmann::json BarSpec(const BarChartFigure& f);
nlohmann::json TrajectoryPlotSpec(const TrajectoryPlotFigure& f);
/// Published vs ours as a dot plot, one spec per unit (mixed units would share an axis otherwise).
std::map<std::string, nlohmann::json> ComparisonSpecs(const std::vector<Comparison>& comparisons);

/// Above this many rows a table of report.html is folded into <details> (charts come first).
inline constexpr size_t kFoldRows = 20;
/// `table_html` (a <table> of `rows` body rows) under an <h3> of `title_html` (inline HTML) up to
/// kFoldRows rows, else folded into <details> whose summary gives the title and the row count.
std::string MaybeFolded(const std::string& title_html, const std::string& table_html, size_t rows);

/// The metrics as method x metric tables (metric_tables.cpp): a name "<metric>/<row>[@<condition>]"
/// puts its value in column <metric> of row <row> in the table of <condition>; columns "<x>_low" and
/// "<x>_high" of one table become one interval column "<x>" shown as [low, high]; names without '/'
/// form a table of their own; per-epoch trace columns (a '@' in <metric>) a folded one. Units in the
/// column headers (MetricUnit), values in people's numbers.
std::string MethodMetricTables(const std::vector<Metric>& metrics);

/// report.html's head-to-head section (head_to_head_html.cpp): an accuracy (or median error) chart,
/// the methods' table, the paired tests with their p-values (raw and Holm-adjusted) and the per-class
/// rows (folded when long).
std::string HeadToHeadSection(const HeadToHead& h, ChartSet* charts);

}  // namespace perceptbench::reports::html
