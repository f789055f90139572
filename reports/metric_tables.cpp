// report.html's method x metric tables (html_parts.h MethodMetricTables): the headline metrics of a
// family are named "<metric>/<method>[@<condition>]" (kit::MetricSink), so one table per condition
// with a row per method and a column per metric replaces one line per metric.
#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "reports/html_parts.h"
#include "reports/text_format.h"

namespace perceptbench::reports::html {
namespace {

// At most this many columns per table: wider tables are cut into several with the same rows, so a
// table fits a 1200 px page at 13 px type (about 10 numeric columns of "[0.439, 1]" width).
constexpr size_t kMaxMetricColumns = 10;

// A metric name taken apart.
struct MetricCell {
  std::string column;     // <metric>
  std::string row;        // <method> (or the rest of the name); "" for a name without '/'
  std::string condition;  // after the last '@' of the rest; "" for none
};

MetricCell Split(const std::string& name) {
  MetricCell c;
  const size_t slash = name.find('/');
  if (slash == std::string::npos) {
    c.column = name;
    return c;
  }
  c.column = name.substr(0, slash);
  c.row = name.substr(slash + 1);
  const size_t at = c.row.rfind('@');
  if (at != std::string::npos) {
    c.condition = c.row.substr(at + 1);
    c.row = c.row.substr(0, at);
  }
  return c;
}

// A column of a table: one metric, or an interval made of a "_low" and a "_high" metric.
struct Column {
  std::string name, unit;
  std::string low, high;  // interval: the two metric columns; else both ""
};

// One table: rows and columns in first-seen order, cells by (row, metric column).
struct MetricGrid {
  std::string title;
  bool trace = false;  // per-epoch trace columns: folded as a whole
  std::vector<std::string> rows;
  std::vector<std::string> metric_columns;
  std::map<std::string, std::string> units;  // metric column -> unit
  std::map<std::pair<std::string, std::string>, double> cells;
};

void AddToGrid(const MetricCell& c, const Metric& m, MetricGrid* g) {
  if (std::find(g->rows.begin(), g->rows.end(), c.row) == g->rows.end()) g->rows.push_back(c.row);
  if (!g->units.count(c.column)) {
    g->metric_columns.push_back(c.column);
    g->units[c.column] = MetricUnit(m);
  }
  g->cells[{c.row, c.column}] = m.value;
}

bool EndsWithText(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The displayed columns: "<x>_low" with a "<x>_high" of the grid become one interval column "<x>"
// (at the place of "_low"), every other metric column stays.
std::vector<Column> DisplayColumns(const MetricGrid& g) {
  std::vector<Column> out;
  for (const std::string& name : g.metric_columns) {
    if (EndsWithText(name, "_high") && g.units.count(name.substr(0, name.size() - 5) + "_low")) continue;
    Column c{name, g.units.at(name), "", ""};
    if (EndsWithText(name, "_low")) {
      const std::string stem = name.substr(0, name.size() - 4);
      if (g.units.count(stem + "_high")) c = Column{stem, g.units.at(name), name, stem + "_high"};
    }
    out.push_back(c);
  }
  return out;
}

std::string CellHtml(const MetricGrid& g, const std::string& row, const Column& c) {
  auto value = [&](const std::string& column) -> std::optional<double> {
    auto it = g.cells.find({row, column});
    if (it == g.cells.end()) return std::nullopt;
    return it->second;
  };
  if (c.low.empty()) return "<td class=\"num\">" + People(value(c.name)) + "</td>";
  const auto low = value(c.low), high = value(c.high);
  return "<td class=\"num\">" + (low && high ? Interval(*low, *high) : std::string("&ndash;")) + "</td>";
}

// The grid as tables of at most kMaxMetricColumns columns each (same rows).
std::string GridHtml(const MetricGrid& g) {
  const std::vector<Column> columns = DisplayColumns(g);
  const size_t parts = std::max<size_t>(1, (columns.size() + kMaxMetricColumns - 1) / kMaxMetricColumns);
  const size_t per_part = (columns.size() + parts - 1) / parts;
  const bool one_row_key = g.rows.size() == 1 && g.rows[0].empty();
  std::string out;
  for (size_t part = 0; part < parts; ++part) {
    const size_t begin = part * per_part, end = std::min(columns.size(), begin + per_part);
    std::string t = "<table class=\"metric-grid\">\n<tr><th>" + std::string(one_row_key ? "" : "method") + "</th>";
    for (size_t c = begin; c < end; ++c) {
      t += "<th>" + H(columns[c].name) + (columns[c].unit.empty() ? "" : " <small>(" + H(columns[c].unit) + ")</small>") +
           "</th>";
    }
    t += "</tr>\n";
    for (const std::string& row : g.rows) {
      t += "<tr><td>" + H(row) + "</td>";
      for (size_t c = begin; c < end; ++c) t += CellHtml(g, row, columns[c]);
      t += "</tr>\n";
    }
    t += "</table>\n";
    const std::string title = H(g.title) + (parts > 1 ? " <small>(" + std::to_string(part + 1) + " of " +
                                                            std::to_string(parts) + ")</small>"
                                                      : std::string());
    out += MaybeFolded(title, t, g.rows.size());
  }
  return out;
}

// A table of the names without '/' (one value each), in the order given.
std::string SingleMetricsHtml(const std::vector<const Metric*>& singles) {
  if (singles.empty()) return "";
  std::string t = "<table class=\"metric-list\">\n" + Th({"metric", "value"});
  for (const Metric* m : singles) {
    t += "<tr><td>" + H(m->name) + "</td><td class=\"num\">" + People(m->value, MetricUnit(*m)) + "</td></tr>\n";
  }
  t += "</table>\n";
  return MaybeFolded("Experiment-wide metrics", t, singles.size());
}

}  // namespace

std::string MethodMetricTables(const std::vector<Metric>& metrics) {
  std::vector<const Metric*> singles;
  std::vector<MetricGrid> grids;            // first-seen order of (condition, trace)
  std::map<std::pair<std::string, bool>, size_t> grid_of;
  for (const Metric& m : metrics) {
    const MetricCell c = Split(m.name);
    if (c.row.empty()) {
      singles.push_back(&m);
      continue;
    }
    const bool trace = c.column.find('@') != std::string::npos;
    auto [it, inserted] = grid_of.try_emplace({c.condition, trace}, grids.size());
    if (inserted) {
      MetricGrid g;
      g.trace = trace;
      g.title = std::string(trace ? "Per-epoch traces" : "Methods × metrics") +
                (c.condition.empty() ? "" : ", " + c.condition);
      grids.push_back(std::move(g));
    }
    AddToGrid(c, m, &grids[it->second]);
  }
  std::string out = SingleMetricsHtml(singles);
  for (const MetricGrid& g : grids) {
    out += g.trace ? "<details class=\"long-table\"><summary>" + H(g.title) + " <span class=\"meta\">(" +
                       std::to_string(g.metric_columns.size()) + " columns, folded)</span></summary>\n" +
                       GridHtml(g) + "</details>\n"
                 : GridHtml(g);
  }
  return out;
}

}  // namespace perceptbench::reports::html
