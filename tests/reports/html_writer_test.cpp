#include "reports/html_writer.h"

#include <gtest/gtest.h>

#include "reports/chart_assets.h"
#include "reports/file_io.h"
#include "reports/report_writer.h"
#include "tests/reports/sample_report.h"
#include "tests/reports/test_util.h"

namespace perceptbench::reports {
namespace {

using testing::FullReport;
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

TEST(ReportHtmlTest, ChartLibraryIsEmbedded) {
  const ChartAssets& a = EmbeddedChartAssets();
  if (!a.available) GTEST_SKIP() << "chart library not embedded (npm ci in reports/assets, then rebuild)";
  EXPECT_GT(a.vega_js.size(), 100000u);
  EXPECT_GT(a.vega_lite_js.size(), 50000u);
  EXPECT_GT(a.vega_embed_js.size(), 10000u);
  EXPECT_NE(std::string(a.versions).find("vega-lite 6.5.0"), std::string::npos);
  auto html = RenderReportHtml(TinyReport(), "h");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find(std::string(a.vega_embed_js.substr(0, 200))), std::string::npos);
  EXPECT_EQ(html->find("sourceMappingURL"), std::string::npos);
}

TEST(ReportHtmlTest, DeterministicForTheSameReport) {
  EXPECT_EQ(*RenderReportHtml(FullReport(), "h"), *RenderReportHtml(FullReport(), "h"));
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
  EXPECT_NE(html->find("Table II, box, recognition rate: <b>91.5</b> (paper 95) %"), std::string::npos);
  EXPECT_EQ(Count(*html, "data-chart=\"history\""), 2u);  // one per experiment in the history
  EXPECT_LT(html->find("b&lt;script&gt;"), html->find(">sample_all_figures<"));  // sorted by id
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
