#include "reports/html_writer.h"

#include <gtest/gtest.h>

#include "reports/chart_assets.h"
#include "reports/file_io.h"
#include "reports/html_parts.h"
#include "reports/report_writer.h"
#include "tests/reports/sample_report.h"
#include "tests/reports/test_util.h"

namespace perceptbench::reports {
namespace {

using testing::FullReport;
using testing::HeadToHeadReport;
using testing::TempDir;
using testing::TinyReport;

size_t Count(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

TEST(ReportHtmlTest, EscapesEveryString) {
  auto html = RenderReportHtml(FullReport(), "cafe");
  ASSERT_TRUE(html.ok()) << html.status().message();
  // The hostile method name and table cell never appear as markup...
  EXPECT_EQ(html->find("<script>alert(1)</script>"), std::string::npos);
  EXPECT_EQ(html->find("<script>x</script>"), std::string::npos);
  EXPECT_EQ(html->find("<b>note</b>"), std::string::npos);
  EXPECT_EQ(html->find("<odd>"), std::string::npos);
  // ...but as text.
  EXPECT_NE(html->find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html->find("M\xc3\xbcller&#39;s &lt;b&gt;note&lt;/b&gt;"), std::string::npos);
  EXPECT_NE(html->find("every figure &lt;type&gt; &amp; &quot;quotes&quot;"), std::string::npos);
  // Only our own script elements: specs JSON, three libraries, the driver.
  const size_t scripts = EmbeddedChartAssets().available ? 5 : 1;
  EXPECT_EQ(Count(*html, "<script"), scripts);
  EXPECT_EQ(Count(*html, "</script>"), scripts);
}

TEST(ReportHtmlTest, HasEverySection) {
  auto html = RenderReportHtml(FullReport(), "cafe");
  ASSERT_TRUE(html.ok());
  for (const char* s : {"id=\"published\"", "id=\"metrics\"", "id=\"tables\"", "id=\"figures\"", "id=\"rows\"",
                        "id=\"provenance\"", "id=\"stand-in\"", "results.csv</code> sha256 <code>cafe</code>",
                        "Table II, box, recognition rate", "+2", "-3.5", "tables/table_2.csv",
                        "PCL returned an empty descriptor &lt;for&gt;", "view has no visible points",
                        "git.commit", "0123456789abcdef", "Content-Security-Policy",
                        "<li>Debug build &lt;test&gt;: timings are not representative</li>"}) {
    EXPECT_NE(html->find(s), std::string::npos) << s;
  }
  // 2 comparison charts (% and deg), 1 confusion matrix, 1 line chart, 2 bar charts.
  EXPECT_EQ(Count(*html, "data-chart=\"comparison\""), 2u);
  EXPECT_EQ(Count(*html, "data-chart=\"confusion_matrix\""), 1u);
  EXPECT_EQ(Count(*html, "data-chart=\"line_chart\""), 1u);
  EXPECT_EQ(Count(*html, "data-chart=\"bar_chart\""), 2u);
  // Nothing outside the inlined libraries refers to the network.
  const std::string before_scripts = html->substr(0, html->find("<script"));
  EXPECT_EQ(before_scripts.find("://"), std::string::npos);
}

TEST(ReportHtmlTest, NumbersForPeopleWithUnitsAndIntervals) {
  auto html = RenderReportHtml(FullReport(), "cafe");
  ASSERT_TRUE(html.ok());
  for (const char* s : {"<b>Size: default</b>", "data-size=\"default\"", ">0.833</td>",  // accuracy 0.8333333333
                        ">3.75\u00b0</td>", ">5.75 ms</td>", ">91.5 %</td>", ">-3.5 %</td>", ">-3.68 %</td>",
                        ">+16.1 points</td>", ">[1.23, 30.1] points</td>", ">confirmed</td>", ">refuted</td>",
                        ">inconclusive</td>", "<details class=\"raw\""}) {
    EXPECT_NE(html->find(s), std::string::npos) << s;
  }
  EXPECT_EQ(html->find(">0.8333333333"), std::string::npos);  // (chart data keep full precision)
  EXPECT_EQ(html->find("16.129"), std::string::npos);
  EXPECT_EQ(html->find("smoke configuration"), std::string::npos);  // not a quick run
}

TEST(ReportHtmlTest, MetricsSharingAMethodAreOneTableWithIntervals) {
  auto html = RenderReportHtml(HeadToHeadReport(), "cafe");
  ASSERT_TRUE(html.ok()) << html.status().message();
  // Two conditions (none, sigma_mm=2), one table each: methods as rows, metrics as columns.
  EXPECT_EQ(Count(*html, "<table class=\"metric-grid\">"), 2u);
  EXPECT_NE(html->find("Methods \u00d7 metrics, sigma_mm=2"), std::string::npos);
  const size_t grid = html->find("<table class=\"metric-grid\">");
  const std::string first = html->substr(grid, html->find("</table>", grid) - grid);
  for (const char* s : {"<th>recognition_rate</th>", "<th>recognition_ci95</th>", "<th>median_rot_err_deg <small>(\u00b0)</small></th>",
                        "<th>recognize_ms <small>(ms)</small></th>", "<tr><td>cvfh</td>", "<tr><td>vfh</td>",
                        ">[0.674, 0.929]</td>", ">0.839</td>"}) {
    EXPECT_NE(first.find(s), std::string::npos) << s;
  }
  EXPECT_EQ(first.find("recognition_ci95_low"), std::string::npos);  // merged into the interval column
  EXPECT_EQ(Count(first, "<tr>"), 4u);  // header + 3 methods
  // A name without '/' has its own table; every metric is still listed once, folded.
  EXPECT_NE(html->find("Experiment-wide metrics"), std::string::npos);
  EXPECT_NE(html->find("<details class=\"metric-details\"><summary>All 31 metrics"), std::string::npos);
  // Charts come before the metric tables.
  EXPECT_LT(html->find("id=\"figures\""), html->find("id=\"metrics\""));
}

TEST(ReportHtmlTest, HeadToHeadSectionComesFirstWithPValues) {
  auto html = RenderReportHtml(HeadToHeadReport(), "cafe");
  ASSERT_TRUE(html.ok()) << html.status().message();
  EXPECT_LT(html->find("id=\"head-to-head\""), html->find("id=\"published\""));
  EXPECT_EQ(Count(*html, "data-chart=\"head_to_head\""), 1u);
  for (const char* s : {"<th>p</th><th>p (Holm)</th>", "<td class=\"num p-value\">0.0386</td>",
                        "<td class=\"num p-value\">0.000123</td>", ">b = 10, c = 2</td>",
                        ">W+ = 871, W&minus; = 960</td>", "<td class=\"good\">cvfh</td>",
                        "<table class=\"head-to-head-classes\">", "<th colspan=\"3\">median rot_err_deg (deg)</th>",
                        ">[0.674, 0.929]</td>", "3 methods on the same 31 trials"}) {
    EXPECT_NE(html->find(s), std::string::npos) << s;
  }
  EXPECT_EQ(html->find("0.03857421875"), std::string::npos);
  // The head-to-head tables are not repeated among the paper's tables.
  ExperimentReport r = HeadToHeadReport();
  r.tables.push_back({"head_to_head_tests", "t", {"p"}, {{"0.5"}}});
  EXPECT_EQ(Count(*RenderReportHtml(r, "cafe"), "tables/head_to_head_tests.csv\">"), 0u);
  // Without a head-to-head there is no such section.
  EXPECT_EQ(RenderReportHtml(FullReport(), "cafe")->find("id=\"head-to-head\""), std::string::npos);
}

TEST(ReportHtmlTest, LongTablesAreFolded) {
  ExperimentReport r = FullReport();
  Table long_table{"long", "Long table", {"i"}, {}};
  for (int i = 0; i < 30; ++i) long_table.rows.push_back({std::to_string(i)});
  r.tables.push_back(long_table);
  auto html = RenderReportHtml(r, "cafe");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("<details class=\"long-table\"><summary>Long table"), std::string::npos);
  EXPECT_NE(html->find("(30 rows, folded)"), std::string::npos);
  EXPECT_NE(html->find("<h3>Table II: recognition rate (%)"), std::string::npos);  // 3 rows: not folded
}

TEST(ReportHtmlTest, QuickRunGreysPublishedRowsAndDrawsNoComparisonChart) {
  ExperimentReport r = FullReport();
  (*r.provenance)["run"]["size"] = "quick";
  auto html = RenderReportHtml(r, "cafe");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("<b>Size: quick</b>"), std::string::npos);
  EXPECT_NE(html->find("<table class=\"published smoke\">"), std::string::npos);
  EXPECT_EQ(Count(*html, "<tr class=\"smoke\"><td>Table II"), r.comparisons.size());
  EXPECT_GE(Count(*html, "smoke configuration, not comparable"), r.comparisons.size());
  EXPECT_EQ(html->find(">-3.5 %</td>"), std::string::npos);  // no difference shown
  EXPECT_EQ(Count(*html, "data-chart=\"comparison\""), 0u);
  // A summary from before sizes had names: run.quick.
  EXPECT_EQ(RunSizeOf(TinyReport()), "quick");
  ExperimentReport unknown = TinyReport();
  unknown.provenance->erase("run");
  EXPECT_EQ(RunSizeOf(unknown), "");
  EXPECT_NE(RenderReportHtml(unknown, "h")->find("<b>Size: unknown</b>"), std::string::npos);
}

TEST(ReportHtmlTest, ChartLibraryIsEmbedded) {
  const ChartAssets& a = EmbeddedChartAssets();
  if (!a.available) GTEST_SKIP() << "chart library not embedded (npm ci in reports/assets, then rebuild)";
  EXPECT_GT(a.vega_js.size(), 100000u);
  EXPECT_GT(a.vega_lite_js.size(), 50000u);
  EXPECT_GT(a.vega_embed_js.size(), 10000u);
  EXPECT_NE(std::string(a.versions).find("vega-lite 6.5.0"), std::string::npos);
  auto html = RenderReportHtml(FullReport(), "h");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find(std::string(a.vega_embed_js.substr(0, 200))), std::string::npos);
  EXPECT_EQ(html->find("sourceMappingURL"), std::string::npos);
}

TEST(ReportHtmlTest, DeterministicForTheSameReport) {
  EXPECT_EQ(*RenderReportHtml(FullReport(), "h"), *RenderReportHtml(FullReport(), "h"));
}

TEST(ReportHtmlTest, TrajectoryPlotIsDrawnWithEqualScalesInPathOrder) {
  const ExperimentReport r = testing::TrajectoryReport();
  auto html = RenderReportHtml(r, "cafe");
  ASSERT_TRUE(html.ok()) << html.status().message();
  EXPECT_EQ(Count(*html, "data-chart=\"trajectory_plot\""), 1u);
  EXPECT_EQ(Count(*html, "data-chart=\"line_chart\""), 2u);
  const nlohmann::json spec = html::TrajectoryPlotSpec(r.trajectory_plots[0]);
  // The plan spans 8 m x 6 m: 560 x 420 px, the same metres per pixel on both axes.
  EXPECT_EQ(spec["width"], 560);
  EXPECT_EQ(spec["height"], 420);
  const nlohmann::json& plan = spec["layer"][0]["data"]["values"];
  ASSERT_EQ(plan.size(), 10u);  // two outlines of 4 corners, each closed by repeating its first corner
  EXPECT_EQ(plan[4]["x"], plan[0]["x"]);
  EXPECT_EQ(plan[4]["i"], 4);
  const nlohmann::json& paths = spec["layer"][1]["data"]["values"];
  EXPECT_EQ(paths.size(), 11u);  // the estimate's NaN point is left out
  EXPECT_EQ(spec["layer"][1]["encoding"]["order"]["field"], "i");  // drawn in path order, not sorted by x
  EXPECT_EQ(spec["layer"][1]["encoding"]["x"]["scale"]["domain"], nlohmann::json::array({0, 8}));
}

TEST(TimingBarChartTest, MedianWithP90Whisker) {
  const BarChartFigure f = MakeTimingBarChart(FullReport().metrics);
  EXPECT_EQ(f.labels, (std::vector<std::string>{"time_ms/describe", "time_ms/match"}));
  EXPECT_EQ(f.values, (std::vector<double>{5.75, 0.6}));
  ASSERT_EQ(f.upper.size(), 2u);
  EXPECT_DOUBLE_EQ(f.upper[0], 8.1);  // p90 of {5, 5.5, 6, 9}: 6 + 0.7 * 3
  EXPECT_DOUBLE_EQ(f.upper[1], 0.68);
  EXPECT_TRUE(MakeTimingBarChart(TinyReport().metrics).upper.size() == 1u);
}

TEST(IndexHtmlTest, ListsExperimentsWithLinksAndHistory) {
  TempDir dir;
  ExperimentReport a = FullReport(), b = TinyReport();
  b.id = "b<script>";
  std::vector<HistoryRow> history = HistoryRowsFromReports({a, b}, "2026-01-01", "c1");
  auto more = HistoryRowsFromReports({a}, "2026-01-02", "c2");
  history.insert(history.end(), more.begin(), more.end());
  ASSERT_TRUE(WriteIndexHtml(dir.str(), {b, a}, history).ok());
  auto html = ReadText(dir / "index.html");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("href=\"sample_all_figures/report.html\""), std::string::npos);
  EXPECT_NE(html->find("href=\"b&lt;script&gt;/report.html\""), std::string::npos);
  EXPECT_EQ(html->find("b<script>"), std::string::npos);
  EXPECT_NE(html->find("Table II, box, recognition rate: <b>91.5 %</b> (paper 95 %, -3.5 %)"), std::string::npos)
      << *html;
  EXPECT_EQ(Count(*html, "data-chart=\"history\""), 2u);  // one per experiment in the history
  EXPECT_LT(html->find("b&lt;script&gt;"), html->find(">sample_all_figures<"));  // sorted by id
}

TEST(IndexHtmlTest, HistoryChartsEveryHeadlineMetric) {
  ExperimentReport r = TinyReport();
  r.id = "p99_many_metrics";
  r.metrics.clear();
  for (int i = 0; i < 12; ++i) {
    r.metrics.push_back({"filler_" + std::to_string(10 + i), 0.5, Direction::kHigherIsBetter, 0.0, false, {}});
  }
  r.metrics.push_back({"headline_rate", 0.6, Direction::kHigherIsBetter, 0.0, false, {}});
  r.comparisons = {{"Table IX, total", 50.0, 60.0, "%", "", "headline_rate"}};
  std::vector<HistoryRow> history = HistoryRowsFromReports({r}, "2026-01-01", "c1");
  IndexOptions options;
  options.max_history_metrics = 3;
  auto html = RenderIndexHtml({r}, history, options);
  ASSERT_TRUE(html.ok());
  // The headline metric is last in the report and still charted; two fillers complete the cap of 3.
  EXPECT_NE(html->find("\"headline_rate\""), std::string::npos);
  EXPECT_NE(html->find("\"filler_10\""), std::string::npos);
  EXPECT_NE(html->find("\"filler_11\""), std::string::npos);
  EXPECT_EQ(html->find("\"filler_12\""), std::string::npos);
}

TEST(IndexHtmlTest, DashboardGroupsByPaperWithSummaryVerdictsAndRunTime) {
  ExperimentReport a = FullReport(), b = TinyReport(), c = FullReport();
  a.id = "p01_table2";
  c.id = "p01_fig5";
  b.id = "p03_field";
  (*b.provenance)["run"] = {{"size", "default"}};
  auto html = RenderIndexHtml({a, b, c}, {});
  ASSERT_TRUE(html.ok());
  // b's "Table I, accuracy" (paper 0.9, ours 0.5, no unit: over 25 % of the paper's) is a gap it does not explain.
  EXPECT_NE(html->find("3 tables from 2 papers at size default; 6 claims: 2 confirmed, 2 refuted, 2 inconclusive; "
                       "<span class=\"bad\">1 unexplained gap</span>; <span class=\"bad\">3 failed rows</span>; "
                       "run time 4 min 10 s."),
            std::string::npos)
      << *html;
  EXPECT_EQ(Count(*html, "<table class=\"dashboard\">"), 2u);  // p01, p03
  EXPECT_LT(html->find("id=\"paper-p01\""), html->find("id=\"paper-p03\""));
  EXPECT_LT(html->find("<code>p01_fig5</code>"), html->find("<code>p01_table2</code>"));
  EXPECT_NE(html->find("data-verdict=\"confirmed\">confirmed</span> cvfh_beats_vfh: +16.1 points [1.23, 30.1]"),
            std::string::npos);
  EXPECT_NE(html->find("<td class=\"num\">2 min 05 s</td>"), std::string::npos);
  EXPECT_NE(html->find("<b>Size: default</b>"), std::string::npos);
  EXPECT_EQ(html->find("smoke configuration"), std::string::npos);
}

TEST(IndexHtmlTest, QuickRunsAreNotHeadlined) {
  ExperimentReport a = FullReport();
  (*a.provenance)["run"]["size"] = "quick";
  auto html = RenderIndexHtml({a}, {});
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("at size quick;"), std::string::npos);
  EXPECT_NE(html->find("<b>Size: quick</b>"), std::string::npos);
  EXPECT_NE(html->find("<tr class=\"smoke\">"), std::string::npos);
  EXPECT_NE(html->find("<span class=\"smoke-label\">smoke configuration, not comparable</span>"), std::string::npos);
  EXPECT_EQ(html->find("91.5"), std::string::npos);
}

TEST(IndexHtmlTest, RowCountsFromSummaryWhenRowsAreNotRead) {
  TempDir dir;
  ASSERT_TRUE(WriteExperimentReport(dir / "sample_all_figures", FullReport()).ok());
  ReadOptions summary_only;
  summary_only.read_rows = false;
  auto reports = ReadExperimentTree(dir.str(), summary_only);
  ASSERT_TRUE(reports.ok()) << reports.status().message();
  ASSERT_TRUE((*reports)[0].rows.empty());
  const RowCounts c = CountRows((*reports)[0]);
  EXPECT_EQ(c.total, 18);
  EXPECT_EQ(c.ok, 16);
  EXPECT_EQ(c.failed, 1);
  EXPECT_EQ(c.skipped, 1);
  auto html = RenderIndexHtml(*reports, {});
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("<td class=\"num\">18</td><td class=\"num\"><span class=\"bad\">1</span>"), std::string::npos);
}

TEST(HistoryCsvTest, AppendAndReadBack) {
  TempDir dir;
  const std::string path = dir / "history.csv";
  EXPECT_EQ(ReadHistoryCsv(path).status().code(), StatusCode::kNotFound);
  ASSERT_TRUE(AppendHistoryCsv(path, HistoryRowsFromReports({TinyReport()}, "2026-01-01", "c1")).ok());
  ASSERT_TRUE(AppendHistoryCsv(path, HistoryRowsFromReports({TinyReport()}, "2026-01-02", "c2")).ok());
  auto text = ReadText(path);
  EXPECT_EQ(*text,
            "date,commit,experiment,metric,value\n"
            "2026-01-01,c1,tiny,accuracy,0.5\n"
            "2026-01-01,c1,tiny,time_ms/describe,506.172835\n"
            "2026-01-02,c2,tiny,accuracy,0.5\n"
            "2026-01-02,c2,tiny,time_ms/describe,506.172835\n");
  auto rows = ReadHistoryCsv(path);
  ASSERT_TRUE(rows.ok());
  EXPECT_EQ(rows->size(), 4u);
  EXPECT_EQ((*rows)[3].commit, "c2");
  EXPECT_EQ(ParseHistoryCsv("date,commit\n", "h.csv").status().message(),
            "h.csv:1: expected header date,commit,experiment,metric,value");
}

}  // namespace
}  // namespace perceptbench::reports
