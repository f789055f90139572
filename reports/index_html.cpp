// index.html: the dashboard over every experiment of an output root. One row per paper table, grouped
// by paper (the experiment id's first part: p01, p03, ..., sanity), with its size, the paper-vs-ours
// differences of its headline numbers, the verdict of each claim with the number that decides it, the
// count of large gaps the experiment file does not explain (reports/gap_audit.h), run time and failed
// rows, with the paper's claims folded under its table (reports/paper_claims.h); a summary line on top; the
// nightly history charts below.
#include "reports/html_writer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "reports/chart_assets.h"
#include "reports/file_io.h"
#include "reports/gap_audit.h"
#include "reports/html_parts.h"
#include "reports/paper_claims.h"

namespace perceptbench::reports {
namespace {

using html::H;
using html::People;
using html::Th;
using nlohmann::json;

std::string PaperKey(const ExperimentReport& r) { return PaperKeyOf(r.id); }

// The sizes of `reports` with their counts, as "default" or "quick (3), default (19)".
std::string SizesText(const std::vector<const ExperimentReport*>& reports) {
  std::map<std::string, int> count;
  for (const ExperimentReport* r : reports) ++count[RunSizeOf(*r)];
  std::string s;
  for (const char* size : {"quick", "default", "full", ""}) {
    auto it = count.find(size);
    if (it == count.end()) continue;
    if (!s.empty()) s += ", ";
    s += std::string(*size ? size : "not recorded") + (count.size() > 1 ? " (" + std::to_string(it->second) + ")" : "");
  }
  return s;
}

// "22 tables from 5 papers at size default; 9 claims: 2 confirmed, 5 refuted, 2 inconclusive; 0 unexplained
// gaps; 0 failed rows; run time 12 min 03 s".
std::string SummaryLine(const std::vector<const ExperimentReport*>& reports) {
  std::set<std::string> papers;
  std::map<ClaimVerdict, int> verdicts;
  int failed = 0, unexplained = 0, assessed = 0;
  double seconds = 0;
  for (const ExperimentReport* r : reports) {
    papers.insert(PaperKey(*r));
    unexplained += CountUnexplainedGaps(*r);
    assessed += GapsAssessed(*r) ? 1 : 0;
    for (const Claim& c : r->claims) ++verdicts[c.verdict];
    failed += CountRows(*r).failed;
    seconds += RunSecondsOf(*r).value_or(0);
  }
  auto plural = [](int n, const std::string& what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); };
  std::string s = plural(static_cast<int>(reports.size()), "table") + " from " +
                  plural(static_cast<int>(papers.size()), "paper") + " at size " + H(SizesText(reports)) + "; ";
  s += plural(verdicts[ClaimVerdict::kConfirmed] + verdicts[ClaimVerdict::kRefuted] +
                  verdicts[ClaimVerdict::kInconclusive], "claim") + ": " +
       std::to_string(verdicts[ClaimVerdict::kConfirmed]) + " confirmed, " +
       std::to_string(verdicts[ClaimVerdict::kRefuted]) + " refuted, " +
       std::to_string(verdicts[ClaimVerdict::kInconclusive]) + " inconclusive; ";
  if (unexplained) {
    s += "<span class=\"bad\">" + plural(unexplained, "unexplained gap") + "</span>; ";
  } else {
    s += assessed || reports.empty() ? "0 unexplained gaps; " : "gaps not assessed (quick run); ";
  }
  s += failed ? "<span class=\"bad\">" + plural(failed, "failed row") + "</span>" : std::string("0 failed rows");
  return "<p class=\"summary-line\" data-summary>" + s + "; run time " + html::Duration(seconds) + ".</p>\n";
}

// Paper vs ours of the first headline numbers: "quantity: ours (paper P, +D unit)". A quick run's rows are
// not headlined (smoke configuration); a report without published values shows its first metrics.
std::string HeadlineCell(const ExperimentReport& r, int max_numbers) {
  if (RunSizeOf(r) == "quick" && !r.comparisons.empty()) {
    return std::string("<span class=\"smoke-label\">") + html::kSmokeLabel + "</span>";
  }
  std::string s;
  int shown = 0;
  for (const Comparison& c : r.comparisons) {
    if (shown >= max_numbers) break;
    if (!c.ours) continue;
    s += (shown++ ? "<br>" : "") + H(c.quantity) + ": <b>" + People(c.ours, c.unit) + "</b>";
    if (c.published) {
      s += " (paper " + People(c.published, c.unit) + ", " + html::SignedPeople(*c.ours - *c.published, c.unit) + ")";
    }
  }
  for (const Metric& m : r.metrics) {
    if (shown >= max_numbers || !r.comparisons.empty()) break;
    if (m.is_timing) continue;
    s += (shown++ ? "<br>" : "") + H(m.name) + ": <b>" + People(m.value, html::MetricUnit(m)) + "</b>";
  }
  return s.empty() ? "&ndash;" : s;
}

// A claim's verdict as a badge.
std::string VerdictBadge(const Claim& c) {
  return std::string("<span class=\"verdict-badge ") + ToString(c.verdict) + "\" data-verdict=\"" +
         ToString(c.verdict) + "\">" + ToString(c.verdict) + "</span>";
}

// The number that decides a claim and its interval, "" when it has neither.
std::string DecidingValue(const Claim& c) {
  std::string s = c.deciding_value ? html::SignedPeople(*c.deciding_value, c.unit) : std::string();
  if (c.interval_low && c.interval_high) s += (s.empty() ? "" : " ") + html::Interval(*c.interval_low, *c.interval_high);
  return s;
}

// Each claim's verdict with the number that decides it and its interval.
std::string ClaimsCell(const ExperimentReport& r) {
  if (r.claims.empty()) return "&ndash;";
  std::string s;
  for (const Claim& c : r.claims) {
    if (!s.empty()) s += "<br>";
    s += VerdictBadge(c) + " " + H(c.id);
    const std::string value = DecidingValue(c);
    if (!value.empty()) s += (c.deciding_value ? ": " : " ") + value;
  }
  return s;
}

// A paper's claims over all its experiments (PaperClaimTables), folded under its dashboard table: each
// claim's statement, verdict, evidence and deciding value, and a link to claims/<paper>_claims.csv.
std::string PaperClaimsSection(const std::string& paper, const std::vector<const ExperimentReport*>& group) {
  std::map<ClaimVerdict, int> verdicts;
  std::string rows;
  int n = 0;
  for (const ExperimentReport* r : group) {
    for (const Claim& c : r->claims) {
      ++verdicts[c.verdict], ++n;
      std::string value = DecidingValue(c);
      if (!c.deciding_value) value = "&ndash;" + (value.empty() ? "" : " " + value);
      rows += "<tr><td>" + H(r->id) + "</td><td>" + H(c.statement) + "</td><td>" + VerdictBadge(c) + "</td><td>" +
              H(c.evidence) + "</td><td>" + value + "</td></tr>\n";
    }
  }
  if (rows.empty()) return "";
  const std::string csv = "claims/" + paper + "_claims.csv";
  return "<details class=\"paper-claims\" data-paper-claims=\"" + H(paper) + "\"><summary>" + H(paper) +
         " claims: " + std::to_string(n) + " (" + std::to_string(verdicts[ClaimVerdict::kConfirmed]) +
         " confirmed, " + std::to_string(verdicts[ClaimVerdict::kRefuted]) + " refuted, " +
         std::to_string(verdicts[ClaimVerdict::kInconclusive]) + " inconclusive) &mdash; <a href=\"" + H(csv) +
         "\">" + H(csv) + "</a></summary>\n<table class=\"paper-claims-table\">\n" +
         Th({"table", "claim (paper)", "verdict", "evidence", "deciding value [95 % interval]"}) + rows +
         "</table></details>\n";
}

// The large gaps without a why (reports/gap_audit.h), red when any; "&ndash;" in a quick run.
std::string UnexplainedGapsCell(const ExperimentReport& r) {
  if (!GapsAssessed(r)) return "&ndash;";
  const int n = CountUnexplainedGaps(r);
  return "<span data-unexplained-gaps=\"" + std::to_string(n) + "\"" + (n ? " class=\"bad\">" : ">") +
         std::to_string(n) + "</span>";
}

std::string DashboardRow(const ExperimentReport& r, const IndexOptions& options) {
  auto link = options.links.find(r.id);
  const std::string href = link != options.links.end() ? link->second : r.id + "/report.html";
  const std::string size = RunSizeOf(r);
  const RowCounts c = CountRows(r);
  const auto seconds = RunSecondsOf(r);
  return std::string("<tr") + (size == "quick" ? " class=\"smoke\"" : "") + "><td><a href=\"" + H(href) + "\">" +
         H(r.source.empty() ? r.id : r.source) + "</a><br><small>" + H(r.title) + "<br><code>" + H(r.id) +
         "</code>" + (r.suite == "nightly" ? " &middot; nightly suite" : "") + "</small></td><td>" + html::SizeBadge(size) + "</td><td>" +
         HeadlineCell(r, options.max_headline_numbers) + "</td><td>" + ClaimsCell(r) + "</td><td class=\"num\">" +
         UnexplainedGapsCell(r) + "</td><td class=\"num\">" +
         (seconds ? html::Duration(*seconds) : "&ndash;") + "</td><td class=\"num\">" + std::to_string(c.total) +
         "</td><td class=\"num\">" + (c.failed ? "<span class=\"bad\">" + std::to_string(c.failed) + "</span>" : "0") +
         "</td></tr>\n";
}

// One panel per experiment of the nightly history: every headline metric of the experiment (the
// metrics its paper-vs-ours comparisons name), then its first other non-timing metrics up to
// options.max_history_metrics.
std::string HistorySection(const std::vector<ExperimentReport>& reports, const std::vector<HistoryRow>& history,
                           const IndexOptions& options, html::ChartSet* charts) {
  std::string b = "<h2 id=\"history\">Nightly history</h2>\n";
  std::map<std::string, std::set<std::string>> metrics_of;  // experiment -> non-timing metric names
  std::set<std::string> timing;
  for (const ExperimentReport& r : reports) {
    for (const Metric& m : r.metrics) {
      if (m.is_timing) timing.insert(r.id + "\n" + m.name);
    }
    for (const Comparison& c : r.comparisons) {
      if (!c.metric.empty()) metrics_of[r.id].insert(c.metric);
    }
  }
  for (const HistoryRow& h : history) {
    if (timing.count(h.experiment + "\n" + h.metric)) continue;
    auto& names = metrics_of[h.experiment];
    if (names.count(h.metric) || static_cast<int>(names.size()) < options.max_history_metrics) {
      names.insert(h.metric);
    }
  }
  for (const auto& [experiment, names] : metrics_of) {
    json values = json::array();
    for (const HistoryRow& h : history) {
      if (h.experiment != experiment || !names.count(h.metric) || !std::isfinite(h.value)) continue;
      values.push_back({{"date", h.date}, {"commit", h.commit}, {"metric", h.metric}, {"value", h.value}});
    }
    if (values.empty()) continue;
    // One panel per metric with its own y scale (accuracy and errors in mm do not share an axis).
    json spec = {{"title", experiment},
                 {"data", {{"values", values}}},
                 {"facet", {{"row", {{"field", "metric"}, {"type", "nominal"}, {"title", nullptr},
                                     {"header", {{"labelAngle", 0}, {"labelAlign", "left"}}}}}}},
                 {"resolve", {{"scale", {{"y", "independent"}}}}},
                 {"spec",
                  {{"width", 560},
                   {"height", 90},
                   {"mark", {{"type", "line"}, {"point", true}}},
                   {"encoding",
                    {{"x", {{"field", "date"}, {"type", "ordinal"}, {"title", "night"}, {"sort", "ascending"}}},
                     {"y", {{"field", "value"}, {"type", "quantitative"}, {"scale", {{"zero", false}}},
                            {"title", nullptr}}},
                     {"tooltip",
                      {{{"field", "date"}, {"type", "ordinal"}},
                       {{"field", "commit"}, {"type", "nominal"}},
                       {{"field", "metric"}, {"type", "nominal"}},
                       {{"field", "value"}, {"type", "quantitative"}}}}}}}}};
    b += charts->Add(spec, "history");
  }
  return b;
}

}  // namespace

Result<std::string> RenderIndexHtml(const std::vector<ExperimentReport>& reports,
                                    const std::vector<HistoryRow>& history, const IndexOptions& options) {
  html::ChartSet charts;
  std::vector<const ExperimentReport*> sorted;
  for (const ExperimentReport& r : reports) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const ExperimentReport* a, const ExperimentReport* b) { return a->id < b->id; });
  std::string b = "<h1>" + H(options.title) + "</h1>\n" + SummaryLine(sorted);
  std::set<std::string> sizes;
  for (const ExperimentReport* r : sorted) sizes.insert(RunSizeOf(*r));
  if (sizes.size() == 1) {
    b += html::SizeBanner(*sizes.begin());
  } else if (!sizes.empty()) {
    b += "<div class=\"size-banner size-mixed\" data-size=\"mixed\"><b>Sizes: " + H(SizesText(sorted)) +
         "</b> &mdash; the experiments ran at different sizes; see each row's size" +
         (sizes.count("quick") ? std::string(". Quick rows are a ") + html::kSmokeLabel : std::string()) +
         ".</div>\n";
  }
  if (!EmbeddedChartAssets().available && !history.empty()) b += html::ChartsMissingNote();
  std::map<std::string, std::vector<const ExperimentReport*>> by_paper;
  for (const ExperimentReport* r : sorted) by_paper[PaperKey(*r)].push_back(r);
  for (const auto& [paper, group] : by_paper) {
    b += "<h2 id=\"paper-" + H(paper) + "\">" + H(paper) + " <small class=\"meta\">" + H(group.front()->citation) +
         "</small></h2>\n<table class=\"dashboard\">\n" +
         Th({"table", "size", "paper vs ours (difference)", "claims (verdict: deciding value [95 % interval])",
             "unexplained gaps", "run time", "rows", "failed"});
    for (const ExperimentReport* r : group) b += DashboardRow(*r, options);
    b += "</table>\n";
    b += PaperClaimsSection(paper, group);
  }
  if (!history.empty()) b += HistorySection(reports, history, options, &charts);
  return RenderPage(options.title, b, charts.specs());
}

Status WriteIndexHtml(const std::string& out_dir, const std::vector<ExperimentReport>& reports,
                      const std::vector<HistoryRow>& history, const IndexOptions& options) {
  PB_ASSIGN_OR_RETURN(std::string html, RenderIndexHtml(reports, history, options));
  PB_RETURN_IF_ERROR(WritePaperClaimTables(out_dir, reports));
  return AtomicWriteText(out_dir + "/index.html", html);
}

}  // namespace perceptbench::reports
