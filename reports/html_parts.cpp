#include "reports/html_parts.h"

#include <cmath>

#include "reports/text_format.h"

namespace perceptbench::reports::html {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string H(std::string_view s) { return HtmlEscape(s); }

std::string People(const std::optional<double>& v, const std::string& unit) {
  if (!v) return "&ndash;";
  const std::string number = FormatForPeople(*v);
  if (unit.empty()) return number;
  const bool attached = unit == "\u00b0";
  return number + (attached ? "" : " ") + H(unit);
}

std::string Interval(double low, double high, const std::string& unit) {
  return "[" + FormatForPeople(low) + ", " + FormatForPeople(high) + "]" + (unit.empty() ? "" : " " + H(unit));
}

std::string SignedPeople(double v, const std::string& unit) {
  return (v > 0 && FormatForPeople(v) != "0" ? "+" : "") + People(v, unit);
}

std::string MetricUnit(const Metric& m) {
  const std::string head = m.name.substr(0, m.name.find_first_of("/@"));
  if (EndsWith(head, "_per_second")) return head.substr(0, head.size() - 11) + "/s";  // "views/s"
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_mm", "mm"}, {"_ms", "ms"}, {"_ms_mean", "ms"}, {"_ms_median", "ms"}, {"_us", "\u00b5s"},
      {"_s", "s"},   {"_deg", "\u00b0"}, {"_pct", "%"}, {"_mib", "MiB"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (EndsWith(head, suffix)) return unit;
  }
  if (head.find("_mm_") != std::string::npos) return "mm";
  if (head.find("_ms_") != std::string::npos || m.is_timing) return "ms";
  return "";
}

std::string ChartsMissingNote() {
  return "<p class=\"charts-missing\">Charts are unavailable: the chart library was not embedded at build "
         "time. Run <code>npm ci</code> in <code>reports/assets</code> (or <code>scripts/setup.sh</code>) "
         "and rebuild.</p>\n";
}

std::string Duration(double seconds) {
  if (!(seconds >= 0)) return "&ndash;";
  const long long s = std::llround(seconds);
  auto two = [](long long v) { return (v < 10 ? "0" : "") + std::to_string(v); };
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + two(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + two(s / 60 % 60) + " min";
}

std::string Th(std::initializer_list<const char*> names) {
  std::string s = "<tr>";
  for (const char* n : names) s += std::string("<th>") + n + "</th>";
  return s + "</tr>\n";
}

std::string SizeBanner(const std::string& size) {
  std::string what;
  if (size == "quick") {
    what = "CI smoke configuration (a few samples per table, seconds per file). Its numbers check that the code "
           "runs; they are not comparable with the paper's. Run <code>--size default</code> for numbers that mean "
           "something.";
  } else if (size == "default") {
    what = "what <code>scripts/run.sh</code> runs: every table at a size whose numbers mean something, with 95 % "
           "intervals where the sample is small; <code>--size full</code> runs the paper's sizes.";
  } else if (size == "full") {
    what = "the paper's sizes (the experiment file as written; what nightly runs).";
  } else {
    what = "not recorded (a run from before sizes had names).";
  }
  const std::string name = size.empty() ? "unknown" : size;
  return "<div class=\"size-banner size-" + H(name) + "\" data-size=\"" + H(name) + "\"><b>Size: " + H(name) +
         "</b> &mdash; " + what + "</div>\n";
}

std::string SizeBadge(const std::string& size) {
  if (size.empty()) return "<span class=\"size size-unknown\">not recorded</span>";
  return "<span class=\"size size-" + H(size) + "\">" + H(size) + "</span>";
}

std::string ChartSet::Add(nlohmann::json spec, const std::string& kind) {
  const std::string id = "chart-" + std::to_string(specs_.size());
  specs_[id] = std::move(spec);
  return "<div class=\"chart\" id=\"" + id + "\" data-chart=\"" + H(kind) + "\"></div>\n";
}

std::string MaybeFolded(const std::string& title_html, const std::string& table_html, size_t rows) {
  if (rows <= kFoldRows) return "<h3>" + title_html + "</h3>\n" + table_html;
  return "<details class=\"long-table\"><summary>" + title_html + " <span class=\"meta\">(" + std::to_string(rows) +
         " rows, folded)</span></summary>\n" + table_html + "</details>\n";
}

}  // namespace perceptbench::reports::html
